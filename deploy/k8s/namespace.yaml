apiVersion: v1
kind: Namespace
metadata:
  name: cuik
  labels:
    app.kubernetes.io/part-of: cuik
