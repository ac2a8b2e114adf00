# The coordinator: exactly one replica (it owns the job store), on a persistent volume.
apiVersion: v1
kind: Service
metadata:
  name: cuik-coordinator
  namespace: cuik
  labels:
    app.kubernetes.io/name: cuik-coordinator
    app.kubernetes.io/part-of: cuik
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: cuik-coordinator
  ports:
    - name: grpc
      port: 7070
      targetPort: grpc
    - name: metrics
      port: 9090
      targetPort: metrics
---
# Governing Service of the StatefulSet (stable name cuik-coordinator-0.cuik-coordinator-pods).
apiVersion: v1
kind: Service
metadata:
  name: cuik-coordinator-pods
  namespace: cuik
  labels:
    app.kubernetes.io/name: cuik-coordinator
    app.kubernetes.io/part-of: cuik
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: cuik-coordinator
  ports:
    - name: grpc
      port: 7070
      targetPort: grpc
---
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: cuik-coordinator
  namespace: cuik
  labels:
    app.kubernetes.io/name: cuik-coordinator
    app.kubernetes.io/part-of: cuik
spec:
  serviceName: cuik-coordinator-pods
  replicas: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: cuik-coordinator
  template:
    metadata:
      labels:
        app.kubernetes.io/name: cuik-coordinator
        app.kubernetes.io/part-of: cuik
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9090"
        prometheus.io/path: /metrics
    spec:
      # Leave time for the store's last commit and the workers' drain on SIGTERM.
      terminationGracePeriodSeconds: 30
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
      containers:
        - name: coordinator
          image: cuik:latest
          imagePullPolicy: IfNotPresent
          command: ["cuik-coordinator"]
          env:
            - name: CUIK_LISTEN
              value: "0.0.0.0:7070"
            - name: CUIK_HEALTH_LISTEN
              value: "0.0.0.0:7071"
            - name: CUIK_METRICS_LISTEN
              value: "0.0.0.0:9090"
            - name: CUIK_DATA
              value: /var/lib/cuik
            - name: CUIK_TOKENS
              value: /etc/cuik/tokens/tokens
            - name: CUIK_TLS_CERT
              value: /etc/cuik/tls/tls.crt
            - name: CUIK_TLS_KEY
              value: /etc/cuik/tls/tls.key
            - name: CUIK_LEASE_SECONDS
              value: "10"
            - name: CUIK_LOG_LEVEL
              value: info
          ports:
            - name: grpc
              containerPort: 7070
            - name: health
              containerPort: 7071
            - name: metrics
              containerPort: 9090
          # Kubelet gRPC probes speak plaintext, so grpc.health.v1 is also served alone on a
          # plaintext port (--health-listen) while 7070 uses TLS.
          readinessProbe:
            grpc:
              port: 7071
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            grpc:
              port: 7071
            initialDelaySeconds: 10
            periodSeconds: 10
            failureThreshold: 3
          resources:
            requests:
              cpu: "1"
              memory: 1Gi
            limits:
              cpu: "2"
              memory: 4Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: tmp
              mountPath: /tmp
            - name: data
              mountPath: /var/lib/cuik
            - name: tls
              mountPath: /etc/cuik/tls
              readOnly: true
            - name: tokens
              mountPath: /etc/cuik/tokens
              readOnly: true
      volumes:
        # The root filesystem is read-only; SQLite (and VACUUM INTO backups) need a scratch folder.
        - name: tmp
          emptyDir: {}
        - name: tls
          secret:
            secretName: cuik-tls
        - name: tokens
          secret:
            secretName: cuik-tokens
            items:
              - key: tokens
                path: tokens
  volumeClaimTemplates:
    - metadata:
        name: data
      spec:
        accessModes: ["ReadWriteOnce"]
        resources:
          requests:
            storage: 10Gi
