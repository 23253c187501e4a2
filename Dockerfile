# clawplan image: the builder stage installs only the build dependencies
# (install-deps.sh --build) and builds grasp_server and grasp_client with the
# script CI uses; the runtime stage carries only the two binaries (debug info
# stripped), the bundled sample and the shared libraries they load
# (install-deps.sh --runtime): no compiler, no test packages, no sources.
#   docker build -t clawplan .          (podman: podman build --format docker,
#                                        which keeps the HEALTHCHECK)
#   docker run --rm -p 50051:50051 clawplan                       # the server
#   docker run --rm -v "$PWD:/data" --entrypoint grasp_client clawplan \
#       analyze /data/scan.xyz --local --units mm
# deploy/image-check.sh builds it from a clean clone and runs it.
FROM debian:bookworm AS builder
WORKDIR /src
COPY deploy/install-deps.sh deploy/install-deps.sh
RUN ./deploy/install-deps.sh --build && rm -rf /var/lib/apt/lists/*
# Only what the build reads, so that changes to docs, tests or deploy scripts
# keep the compile layer cached (.dockerignore keeps build trees out anyway).
COPY CMakeLists.txt ./
COPY cmake cmake
COPY core core
COPY proto proto
COPY flags flags
COPY server server
COPY client client
COPY cli cli
COPY robot robot
COPY deploy/build.sh deploy/build.sh
RUN CLAWPLAN_BUILD_DIR=/build CLAWPLAN_BUILD_TARGETS="grasp_server grasp_client" \
      ./deploy/build.sh -DCLAWPLAN_BUILD_TESTS=OFF -DCLAWPLAN_BUILD_BENCHMARKS=OFF \
 && strip --strip-debug /build/bin/grasp_server /build/bin/grasp_client

FROM debian:bookworm-slim AS runtime
COPY deploy/install-deps.sh /tmp/install-deps.sh
RUN /tmp/install-deps.sh --runtime && rm -rf /var/lib/apt/lists/* /tmp/install-deps.sh
COPY --from=builder /build/bin/grasp_server /usr/local/bin/grasp_server
COPY --from=builder /build/bin/grasp_client /usr/local/bin/grasp_client
COPY deploy/sample /usr/local/share/clawplan/sample
# uid and gid 10001 (deploy/k8s/deployment.yaml: runAsUser/runAsGroup).
RUN groupadd --gid 10001 clawplan \
 && useradd --uid 10001 --gid 10001 --no-log-init --home-dir /nonexistent --shell /usr/sbin/nologin clawplan
USER clawplan
ENV CLAWPLAN_LISTEN=0.0.0.0:50051
EXPOSE 50051
HEALTHCHECK --interval=30s --timeout=5s --start-period=5s \
  CMD ["/usr/local/bin/grasp_client", "health", "--server", "127.0.0.1:50051", "--deadline-s", "3", "--attempts", "1"]
# SIGTERM (docker stop, the kubelet): stop accepting, NOT_SERVING, drain.
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/local/bin/grasp_server"]
