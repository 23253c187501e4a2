# clawplan with Docker Compose: one grasp_server and an example client job.
#   cd deploy && docker compose up --build          # server + one analysis of the sample wall
#   docker compose up -d server                     # only the server, on localhost:50051
#   docker compose run --rm analyze                 # run the example job again
# Server flags come from CLAWPLAN_* variables (grasp_server --help lists them;
# a flag given on the command line wins). Values below can be overridden from
# the shell or a deploy/.env file, e.g. CLAWPLAN_WORKERS=8 docker compose up.
# Checked by tests/deploy/deploy_manifests_test.py (ctest -R deploy_manifests).
name: clawplan

services:
  server:
    build:
      context: ..
      dockerfile: Dockerfile
    image: clawplan:latest
    # The image's ENTRYPOINT is /usr/local/bin/grasp_server; no command needed.
    environment:
      CLAWPLAN_LISTEN: "0.0.0.0:50051"
      CLAWPLAN_COMPUTE_THREADS: "${CLAWPLAN_COMPUTE_THREADS:-2}"  # compute threads (the CPUs it gets)
      CLAWPLAN_COMPUTE_NICE: "${CLAWPLAN_COMPUTE_NICE:-10}"   # compute below the network threads
      CLAWPLAN_WORKERS: "${CLAWPLAN_WORKERS:-2}"          # analyses that run at once
      CLAWPLAN_QUEUE: "${CLAWPLAN_QUEUE:-0}"              # waiting requests (0: refuse at once, README)
      CLAWPLAN_MAX_POINTS: "${CLAWPLAN_MAX_POINTS:-5000000}"
      CLAWPLAN_LOG_LEVEL: "${CLAWPLAN_LOG_LEVEL:-info}"
      # Prometheus metrics at /metrics (no token, no TLS on that port), on
      # all of the container's interfaces so compose can publish it; the
      # host gets it on loopback only (ports: below): curl localhost:9090/metrics
      CLAWPLAN_METRICS_LISTEN: "${CLAWPLAN_METRICS_LISTEN:-0.0.0.0:9090}"
      # Optional bearer token, passed through from the shell (or deploy/.env)
      # only when set there: no value here means "unset in the container" =
      # no authentication. Never give it an empty default: grasp_server
      # refuses an empty token (exit 2). The health service stays open, so
      # the healthcheck needs no token; the analyze job below then does.
      # A file is safer than a variable (not in `docker inspect`):
      #   CLAWPLAN_TOKEN_FILE: /run/secrets/clawplan_token  + secrets: below
      CLAWPLAN_TOKEN:
      # Optional TLS (uncomment together with the volume below):
      # CLAWPLAN_TLS_CERT: /etc/clawplan/tls/tls.crt
      # CLAWPLAN_TLS_KEY: /etc/clawplan/tls/tls.key
      # CLAWPLAN_TLS_CLIENT_CA: /etc/clawplan/tls/ca.crt   # mutual TLS
    ports:
      - "50051:50051"
      - "127.0.0.1:9090:9090"             # metrics: the host's loopback only
    # volumes:
    #   - ./tls:/etc/clawplan/tls:ro     # tls.crt, tls.key (and ca.crt), readable by uid 10001
    # secrets: [clawplan_token]           # with CLAWPLAN_TOKEN_FILE above
    healthcheck:
      # With TLS on, add "--tls-ca", "/etc/clawplan/tls/ca.crt" (and
      # "--tls-server-name", "<name in the certificate>") to this command.
      test: ["CMD", "/usr/local/bin/grasp_client", "health", "--server", "127.0.0.1:50051", "--deadline-s", "3", "--attempts", "1"]
      interval: 10s
      timeout: 5s
      retries: 3
      start_period: 5s
    # SIGTERM: the server stops accepting, reports NOT_SERVING and lets
    # in-flight calls finish for CLAWPLAN_SHUTDOWN_GRACE_S (30 s); give it more.
    stop_grace_period: 40s
    restart: unless-stopped

  # Example client job: analyses the wall bundled in the image on the server,
  # with the demo's millimetre-scale parameters (deploy/sample/README.md).
  analyze:
    image: clawplan:latest
    entrypoint: ["/usr/local/bin/grasp_client"]
    command:
      - analyze
      - /usr/local/share/clawplan/sample/rock_fracture_izok.xyz
      - --units
      - mm
      - --wall-frame
      - --resample
      - 0.1mm
      - --hook-radius
      - 0.25mm
      - --theta-min
      - "30"
      - --claw-directions
      - --server
      - server:50051
      - --deadline-s
      - "120"
      - --attempts
      - "3"
      # With a token:  - --token-file
      #                - /run/secrets/clawplan_token   (and secrets: [clawplan_token])
      # With TLS:     - --tls-ca /etc/clawplan/tls/ca.crt --tls-server-name <name>
    depends_on:
      server:
        condition: service_healthy
    restart: "no"
    # secrets: [clawplan_token]

# secrets:
#   clawplan_token:
#     file: ./clawplan_token.txt     # one line, the bearer token; keep it out of git
