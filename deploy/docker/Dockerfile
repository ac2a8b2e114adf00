# syntax=docker/dockerfile:1
# Cuik service image: cuik-coordinator, cuik-worker and the cuik client.
#   docker build -f deploy/docker/Dockerfile -t cuik:latest .        (from the repository root)
# Stage 1 builds with the project's own dependency script and CMake preset; stage 2 holds only the
# three binaries and the shared libraries they load (collected with ldd), on bookworm-slim.

FROM debian:bookworm AS build
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /src
COPY deploy/install-deps.sh deploy/install-deps.sh
RUN bash deploy/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY CMakeLists.txt CMakePresets.json ./
COPY common common
COPY proto proto
COPY server server
COPY worker worker
COPY client client
RUN cmake --preset default -DCUIK_BUILD_TESTS=OFF -DCUIK_BUILD_BENCH=OFF \
 && cmake --build --preset default --target cuik-coordinator cuik-worker cuik
COPY deploy/docker/collect-runtime.sh deploy/docker/collect-runtime.sh
RUN bash deploy/docker/collect-runtime.sh /out \
      build/server/cuik-coordinator build/worker/cuik-worker build/client/cuik

FROM debian:bookworm-slim AS runtime
# ca-certificates: TLS to a coordinator whose certificate chains to a public CA; sqlite3: online
# backups of the job store (docs/operations.md).
RUN apt-get update -qq && apt-get install -y -qq --no-install-recommends ca-certificates sqlite3 \
 && rm -rf /var/lib/apt/lists/* \
 && groupadd --system --gid 10001 cuik \
 && useradd --system --uid 10001 --gid cuik --home-dir /var/lib/cuik --shell /usr/sbin/nologin cuik \
 && mkdir -p /var/lib/cuik /etc/cuik && chown cuik:cuik /var/lib/cuik
COPY --from=build /out/lib/ /usr/local/lib/cuik/
COPY --from=build /out/bin/ /usr/local/bin/
ENV LD_LIBRARY_PATH=/usr/local/lib/cuik
USER 10001:10001
WORKDIR /var/lib/cuik
VOLUME /var/lib/cuik
# 7070 gRPC (jobs, work, grpc.health.v1), 9090 Prometheus metrics (with --metrics-listen).
EXPOSE 7070 9090
CMD ["cuik-coordinator", "--listen", "0.0.0.0:7070", "--data", "/var/lib/cuik", "--metrics-listen", "0.0.0.0:9090"]
