# sdofweb on Kubernetes: each pod runs the image of deploy/Dockerfile, that is one machine's
# deployment (supervisord, K = 2 app processes, nginx with its own process affinity). The Ingress
# keeps each browser on one pod with a cookie of its own; inside the pod, nginx keeps it on one
# process. Before applying, create the shared cookie secret once:
#
#     kubectl create secret generic sdofweb-cookie-secret \
#         --from-literal=cookie-secret="$(python -c 'import secrets; print(secrets.token_urlsafe(32))')"
#     kubectl apply -f deploy/kubernetes/sdofweb.yaml
#
# Checked offline against the Kubernetes schemas by tests/deploy/test_deploy.py (kubernetes-validate).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: sdofweb
  labels:
    app.kubernetes.io/name: sdofweb
spec:
  # No replicas here: the HorizontalPodAutoscaler below sets them (2 to 8) from the pods' CPU.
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
      # Pods on different nodes (and zones) where the cluster has them: a node that fails takes
      # one pod's students, not the class.
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: sdofweb
        - maxSkew: 1
          topologyKey: topology.kubernetes.io/zone
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: sdofweb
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
          # Each app process is probed inside the pod every 0.5 s by deploy/watch.py, which has
          # supervisord restart one that hangs; these probes judge the pod. Ready: one of its
          # processes answers within 2 s (nginx tries each in turn). Alive: nginx answers by
          # itself, so a pod busy with a class, or with one hung process, is never restarted.
          startupProbe:
            httpGet:
              path: /_sdofweb/ready
              port: http
            periodSeconds: 2
            timeoutSeconds: 5
            failureThreshold: 60
          readinessProbe:
            httpGet:
              path: /_sdofweb/ready
              port: http
            periodSeconds: 5
            timeoutSeconds: 5
            failureThreshold: 2
          livenessProbe:
            httpGet:
              path: /_sdofweb/alive
              port: http
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 6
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
    # A browser whose pod is gone (replaced, scaled down, failed) gets another and a new cookie.
    nginx.ingress.kubernetes.io/session-cookie-change-on-failure: "true"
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
# A drain takes one pod at a time, whatever the replicas (minAvailable: 2 with 2 replicas would
# stop every drain); a pod that is not ready may always go.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: sdofweb
spec:
  maxUnavailable: 1
  unhealthyPodEvictionPolicy: AlwaysAllow
  selector:
    matchLabels:
      app.kubernetes.io/name: sdofweb
---
# Pods from the CPU they use against their request (2 cores): a core holds its students at p95
# 250 ms up to about 53 % busy (deploy/README.md, "How many students a core holds"); past that
# a pod is added. Up at once when a class arrives, down only after 10 quiet minutes and one pod
# at a time: a pod removed takes its students' sessions with it.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: sdofweb
  labels:
    app.kubernetes.io/name: sdofweb
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: sdofweb
  minReplicas: 2
  maxReplicas: 8
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 53
  behavior:
    scaleUp:
      stabilizationWindowSeconds: 0
      policies:
        - type: Pods
          value: 2
          periodSeconds: 30
    scaleDown:
      stabilizationWindowSeconds: 600
      policies:
        - type: Pods
          value: 1
          periodSeconds: 300
