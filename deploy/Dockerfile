# sdofweb for several machines: one image holds the whole deployment of one machine (supervisord,
# K app processes, nginx in front), so that a pod behaves as the teacher's machine does. Build from
# the repository's root:
#
#     docker build -f deploy/Dockerfile -t sdofweb:0.1.0 .
#     docker run --rm -p 8080:8080 sdofweb:0.1.0
#
# Each container draws its own cookie secret unless given one: with more than one replica, give
# them all the same file (`--cookie-secret-file`; Kubernetes: a Secret, see deploy/kubernetes/).
# The base image by tag only: pin it by digest on a machine that reaches Docker Hub, with the
# digest of the image index (every platform) that `docker buildx imagetools inspect
# python:3.11-slim-bookworm` prints under "Digest:", as
#     FROM python:3.11-slim-bookworm@sha256:<that digest>
# (tests/deploy/test_deploy.py expects it; the tag is rebuilt about monthly, so bump it then).
FROM python:3.11-slim-bookworm

# Debian's nginx, as on the teacher's machine. Debian stable's point releases are the pin.
# hadolint ignore=DL3008
RUN apt-get update \
    && apt-get install -y --no-install-recommends nginx \
    && rm -rf /var/lib/apt/lists/* \
    && useradd --system --uid 10001 --create-home --home-dir /home/sdofweb --shell /usr/sbin/nologin sdofweb

WORKDIR /opt/sdofweb
COPY pyproject.toml README.md app.py ./
COPY .streamlit/ .streamlit/
COPY sdofweb/ sdofweb/
COPY pages/ pages/
COPY deploy/ deploy/
# hadolint ignore=DL3013
RUN pip install --no-cache-dir ".[deploy]" \
    && python deploy/serve.py --configure-only --run-dir /tmp/sdofweb-build \
        --static-dir /opt/sdofweb/static \
    && rm -rf /tmp/sdofweb-build

USER 10001
EXPOSE 8080
HEALTHCHECK --interval=30s --timeout=5s \
    CMD ["python", "-c", "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8080/_sdofweb/ready', timeout=4)"]
# K = 2 app processes: give the container 2 cores (Kubernetes: requests.cpu 2).
CMD ["python", "deploy/serve.py", "--processes", "2", "--listen", "0.0.0.0", "--port", "8080", \
     "--run-dir", "/tmp/sdofweb", "--static-dir", "/opt/sdofweb/static"]
