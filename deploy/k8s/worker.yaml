# Workers: stateless, any number, scaled on CPU. SIGTERM drains (unfinished boxes go back at once).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: cuik-worker
  namespace: cuik
  labels:
    app.kubernetes.io/name: cuik-worker
    app.kubernetes.io/part-of: cuik
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: cuik-worker
  template:
    metadata:
      labels:
        app.kubernetes.io/name: cuik-worker
        app.kubernetes.io/part-of: cuik
    spec:
      terminationGracePeriodSeconds: 15
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
      containers:
        - name: worker
          image: cuik:latest
          imagePullPolicy: IfNotPresent
          command: ["cuik-worker"]
          env:
            - name: CUIK_COORDINATOR
              value: cuik-coordinator:7070
            # One task thread per CPU of the limit (the node's core count would oversubscribe).
            - name: CUIK_WORKER_THREADS
              valueFrom:
                resourceFieldRef:
                  containerName: worker
                  resource: limits.cpu
            - name: CUIK_WORKER_ID
              valueFrom:
                fieldRef:
                  fieldPath: metadata.name
            - name: CUIK_TOKEN
              valueFrom:
                secretKeyRef:
                  name: cuik-tokens
                  key: worker-token
            - name: CUIK_TLS_CA
              value: /etc/cuik/tls/ca.crt
            - name: CUIK_LOG_LEVEL
              value: info
          # A worker serves nothing: it lives while its process does (it retries a lost
          # coordinator by itself), so it needs no probe.
          resources:
            requests:
              cpu: "2"
              memory: 512Mi
            limits:
              cpu: "2"
              memory: 2Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: tmp
              mountPath: /tmp
            - name: tls
              mountPath: /etc/cuik/tls
              readOnly: true
      volumes:
        # The root filesystem is read-only; SQLite (and VACUUM INTO backups) need a scratch folder.
        - name: tmp
          emptyDir: {}
        - name: tls
          secret:
            secretName: cuik-tls
            items:
              - key: ca.crt
                path: ca.crt
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: cuik-worker
  namespace: cuik
  labels:
    app.kubernetes.io/name: cuik-worker
    app.kubernetes.io/part-of: cuik
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: cuik-worker
  minReplicas: 1
  maxReplicas: 20
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    # Busy workers mean queued boxes; idle ones poll. Scale down slowly so a short lull between
    # jobs does not drain the pool.
    scaleDown:
      stabilizationWindowSeconds: 300
