apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: cuik
resources:
  - namespace.yaml
  - coordinator.yaml
  - worker.yaml
# Secrets are not listed: create them from real files (deploy/README.md), or add
# secrets.example.yaml here after replacing its values.
