# sdofweb on Kubernetes: each pod runs the image of deploy/Dockerfile, that is one machine's
# deployment (supervisord, K = 2 app processes, nginx with its own process affinity). The Ingress
# keeps each browser on one pod with a cookie of its own; inside the pod, nginx keeps it on one
# process. Before applying, create the shared cookie secret once:
#
#     kubectl create secret generic sdofweb-cookie-secret \
#         --from-literal=cookie-secret="$(python -c 'import secrets; print(secrets.token_urlsafe(32))')"
#     kubectl apply -f deploy/kubernetes/sdofweb.yaml
#
# Checked offline against the Kubernetes schemas by tests/test_deploy.py (kubernetes-validate).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: sdofweb
  labels:
    app.kubernetes.io/name: sdofweb
spec:
  replicas: 3
  selector:
    matchLabels:
      app.kubernetes.io/name: sdofweb
  template:
    metadata:
      labels:
        app.kubernetes.io/name: sdofweb
    spec:
      # A rolling update must not drop a lecture: the old pod stays until the new one is ready,
      # and a pod being stopped gets time for its sessions' last messages.
      terminationGracePeriodSeconds: 30
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: sdofweb
          image: sdofweb:0.1.0
          args:
            - python
            - deploy/serve.py
            - --processes
            - "2"
            - --listen
            - 0.0.0.0
            - --port
            - "8080"
            - --run-dir
            - /tmp/sdofweb
            - --static-dir
            - /opt/sdofweb/static
            - --cookie-secret-file
            - /etc/sdofweb/cookie-secret
          ports:
            - name: http
              containerPort: 8080
          readinessProbe:
            httpGet:
              path: /_stcore/health
              port: http
            periodSeconds: 5
          livenessProbe:
            httpGet:
              path: /_stcore/health
              port: http
            initialDelaySeconds: 30
            periodSeconds: 20
            failureThreshold: 3
          resources:
            # One app process per core (deploy/README.md): K = 2 needs 2 cores.
            requests:
              cpu: "2"
              memory: 512Mi
            limits:
              memory: 1Gi
          securityContext:
            allowPrivilegeEscalation: false
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: cookie-secret
              mountPath: /etc/sdofweb
              readOnly: true
      volumes:
        - name: cookie-secret
          secret:
            secretName: sdofweb-cookie-secret
            items:
              - key: cookie-secret
                path: cookie-secret
---
apiVersion: v1
kind: Service
metadata:
  name: sdofweb
  labels:
    app.kubernetes.io/name: sdofweb
spec:
  selector:
    app.kubernetes.io/name: sdofweb
  ports:
    - name: http
      port: 80
      targetPort: http
---
# ingress-nginx: cookie affinity to a pod (not the client address: a class behind one NAT would
# land on one pod), websockets kept open for a lecture, uploads up to the apps' 20 MB.
apiVersion: networking.k8s.io/v1
kind: Ingress
metadata:
  name: sdofweb
  labels:
    app.kubernetes.io/name: sdofweb
  annotations:
    nginx.ingress.kubernetes.io/affinity: cookie
    nginx.ingress.kubernetes.io/affinity-mode: persistent
    nginx.ingress.kubernetes.io/session-cookie-name: sdofweb_pod
    nginx.ingress.kubernetes.io/session-cookie-samesite: Lax
    nginx.ingress.kubernetes.io/session-cookie-path: /
    nginx.ingress.kubernetes.io/proxy-read-timeout: "3600"
    nginx.ingress.kubernetes.io/proxy-send-timeout: "3600"
    nginx.ingress.kubernetes.io/proxy-body-size: 21m
spec:
  ingressClassName: nginx
  rules:
    - http:
        paths:
          - path: /
            pathType: Prefix
            backend:
              service:
                name: sdofweb
                port:
                  name: http
---
# A node drained during a lecture keeps at least two pods serving.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: sdofweb
spec:
  minAvailable: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: sdofweb
