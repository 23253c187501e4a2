# clawplan image: the builder stage installs the build dependencies with the
# project's own script and builds with the same script CI uses; the runtime
# stage carries only the binaries and the shared libraries they load.
#   docker build -t clawplan .
#   docker run --rm -p 50051:50051 clawplan                       # the server
#   docker run --rm -v "$PWD:/data" --entrypoint grasp_client clawplan \
#       analyze /data/scan.xyz --local --units mm
FROM debian:bookworm AS builder
WORKDIR /src
COPY deploy/install-deps.sh deploy/install-deps.sh
RUN ./deploy/install-deps.sh
COPY . .
RUN CLAWPLAN_BUILD_DIR=/build ./deploy/build.sh -DCLAWPLAN_BUILD_TESTS=OFF -DCLAWPLAN_BUILD_BENCHMARKS=OFF

FROM debian:bookworm-slim AS runtime
COPY deploy/install-deps.sh /usr/local/share/clawplan/install-deps.sh
RUN /usr/local/share/clawplan/install-deps.sh --runtime && rm -rf /var/lib/apt/lists/*
COPY --from=builder /build/bin/grasp_server /usr/local/bin/grasp_server
COPY --from=builder /build/bin/grasp_client /usr/local/bin/grasp_client
COPY deploy/sample /usr/local/share/clawplan/sample
RUN useradd --system --uid 10001 --home-dir /nonexistent --shell /usr/sbin/nologin clawplan
USER clawplan
ENV CLAWPLAN_LISTEN=0.0.0.0:50051
EXPOSE 50051
HEALTHCHECK --interval=30s --timeout=5s --start-period=5s \
  CMD ["/usr/local/bin/grasp_client", "health", "--server", "127.0.0.1:50051", "--deadline-s", "3", "--attempts", "1"]
ENTRYPOINT ["/usr/local/bin/grasp_server"]
