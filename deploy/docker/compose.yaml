# One coordinator with its job store on a named volume, and a scalable pool of workers.
#   docker compose -f deploy/docker/compose.yaml up -d --build
#   docker compose -f deploy/docker/compose.yaml up -d --scale worker=4
#   cuik solve robot.cuik --server 127.0.0.1:7070
# Open mode (no tokens, no TLS): bind the published ports to localhost only, as below, or add a
# token file (CUIK_TOKENS) and certificates before exposing them.
name: cuik
services:
  coordinator:
    image: cuik:latest
    build:
      context: ../..
      dockerfile: deploy/docker/Dockerfile
    command: ["cuik-coordinator"]
    environment:
      CUIK_LISTEN: "0.0.0.0:7070"
      CUIK_DATA: /var/lib/cuik
      CUIK_METRICS_LISTEN: "0.0.0.0:9090"
      CUIK_LEASE_SECONDS: "10"
      CUIK_LOG_LEVEL: info
    volumes:
      - cuik-data:/var/lib/cuik
    ports:
      - "127.0.0.1:7070:7070"
      - "127.0.0.1:9090:9090"
    # Lists jobs over the real gRPC API: healthy once the store is open and the server is up.
    healthcheck:
      test: ["CMD", "cuik", "jobs", "--server", "127.0.0.1:7070"]
      interval: 10s
      timeout: 5s
      retries: 3
      start_period: 5s
    stop_grace_period: 10s
    restart: unless-stopped
  worker:
    image: cuik:latest
    command: ["cuik-worker"]
    environment:
      CUIK_COORDINATOR: "coordinator:7070"
      CUIK_LOG_LEVEL: info
    depends_on:
      coordinator:
        condition: service_healthy
    deploy:
      replicas: 2
      resources:
        limits:
          cpus: "2"
          memory: 1g
    # SIGTERM drains: running tasks hand back their unfinished boxes at once.
    stop_grace_period: 15s
    restart: unless-stopped
volumes:
  cuik-data:
