# grasp_server pods. Parameters: configmap.yaml (envFrom); token and TLS:
# optional Secrets (secret.example.yaml). Probes use the kubelet's native
# gRPC probe against grpc.health.v1.Health, which grasp_server serves (and
# keeps open without a token); on SIGTERM the server reports NOT_SERVING,
# so readiness drops while in-flight calls finish.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: grasp-planner
  labels:
    app.kubernetes.io/name: grasp-planner
    app.kubernetes.io/component: server
    app.kubernetes.io/part-of: clawplan
spec:
  # No fixed replicas: hpa.yaml owns the count (min 2).
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: grasp-planner
      app.kubernetes.io/component: server
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxUnavailable: 0
      maxSurge: 1
  template:
    metadata:
      labels:
        app.kubernetes.io/name: grasp-planner
        app.kubernetes.io/component: server
        app.kubernetes.io/part-of: clawplan
      # For a Prometheus that discovers pods by these annotations (the
      # common kubernetes-pods scrape job); with the Prometheus Operator use
      # servicemonitor.example.yaml instead. The port is the ConfigMap's
      # CLAWPLAN_METRICS_LISTEN.
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9090"
        prometheus.io/path: "/metrics"
    spec:
      # Longer than CLAWPLAN_SHUTDOWN_GRACE_S (30) so in-flight analyses finish.
      terminationGracePeriodSeconds: 40
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001          # the image's 'clawplan' user (Dockerfile)
        runAsGroup: 10001
        fsGroup: 10001            # makes the mounted Secret files readable
        seccompProfile:
          type: RuntimeDefault
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: grasp-planner
              app.kubernetes.io/component: server
      containers:
        - name: grasp-server
          # Build with `docker build -t clawplan .` and push to your registry;
          # replace with registry/clawplan:<version>.
          image: clawplan:latest
          imagePullPolicy: IfNotPresent
          command: ["/usr/local/bin/grasp_server"]
          ports:
            - name: grpc
              containerPort: 50051
              protocol: TCP
            # Prometheus metrics (CLAWPLAN_METRICS_LISTEN in the ConfigMap):
            # plain HTTP without a token, for the cluster's monitoring only.
            - name: metrics
              containerPort: 9090
              protocol: TCP
          env:
            # Listen on all interfaces (the image sets this too).
            - name: CLAWPLAN_LISTEN
              value: "0.0.0.0:50051"
            # Optional bearer token: unset (no authentication) when the
            # Secret grasp-planner-auth does not exist.
            - name: CLAWPLAN_TOKEN
              valueFrom:
                secretKeyRef:
                  name: grasp-planner-auth
                  key: token
                  optional: true
          envFrom:
            - configMapRef:
                name: grasp-planner-config
          resources:
            requests:
              cpu: "2"
              memory: 1Gi
            limits:
              cpu: "2"
              memory: 3Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          startupProbe:
            grpc:
              port: 50051
            periodSeconds: 2
            failureThreshold: 15
          readinessProbe:
            grpc:
              port: 50051
            periodSeconds: 5
            timeoutSeconds: 3
            failureThreshold: 2
          livenessProbe:
            grpc:
              port: 50051
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 3
          # With TLS on (CLAWPLAN_TLS_* in configmap.yaml) the kubelet's gRPC
          # probe (plaintext only) fails; use this form for all three probes:
          #   exec:
          #     command: ["/usr/local/bin/grasp_client", "health",
          #               "--server", "127.0.0.1:50051",
          #               "--tls-ca", "/etc/clawplan/tls/ca.crt",
          #               "--tls-server-name", "<name in the certificate>",
          #               "--deadline-s", "3", "--attempts", "1"]
          volumeMounts:
            - name: tls
              mountPath: /etc/clawplan/tls
              readOnly: true
      volumes:
        # Optional: the pod starts without the Secret (the directory is then
        # empty); the server only reads it when CLAWPLAN_TLS_* are set.
        - name: tls
          secret:
            secretName: grasp-planner-tls
            optional: true
            defaultMode: 0440
