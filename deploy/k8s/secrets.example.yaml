# Example Secrets: replace every value before applying (or create them with kubectl, see
# deploy/README.md). The coordinator certificate must name the Service: cuik-coordinator,
# cuik-coordinator.cuik, cuik-coordinator.cuik.svc (workers verify it against ca.crt).
apiVersion: v1
kind: Secret
metadata:
  name: cuik-tls
  namespace: cuik
  labels:
    app.kubernetes.io/part-of: cuik
type: kubernetes.io/tls
stringData:
  tls.crt: "REPLACE: PEM certificate of the coordinator"
  tls.key: "REPLACE: PEM private key of the coordinator"
  ca.crt: "REPLACE: PEM certificate of the CA that signed tls.crt"
---
# tokens: the coordinator's --tokens file, one 'client|worker|admin SUBJECT TOKEN' per line.
# worker-token: the token of the 'worker' line, which every worker pod sends.
apiVersion: v1
kind: Secret
metadata:
  name: cuik-tokens
  namespace: cuik
  labels:
    app.kubernetes.io/part-of: cuik
type: Opaque
stringData:
  tokens: |
    worker pool REPLACE-WORKER-TOKEN
    admin ops REPLACE-ADMIN-TOKEN
    client alice REPLACE-CLIENT-TOKEN
  worker-token: REPLACE-WORKER-TOKEN
