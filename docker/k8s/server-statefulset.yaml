# Alternative to deployment.yaml for many replicas that each keep a persistent
# store: a StatefulSet gives every replica its own volume claim.
apiVersion: apps/v1
kind: StatefulSet  # like deployment.yaml, with a persistent store volume per replica
metadata:
  name: murk-server
  labels: {app: murk-server}
spec:
  serviceName: murk-server
  replicas: 2
  selector:
    matchLabels: {app: murk-server}
  template:
    metadata:
      labels: {app: murk-server}
    spec:
      securityContext: {runAsNonRoot: true, fsGroup: 999}
      containers:
        - name: server
          image: murk:latest
          args: ["--cache-mb", "4096", "--max-streams", "8"]
          ports: [{name: grpc, containerPort: 50051}]
          resources:
            requests: {cpu: "2", memory: 6Gi}
            limits: {memory: 8Gi}
          readinessProbe:
            grpc: {port: 50051}
            periodSeconds: 10
          livenessProbe:
            grpc: {port: 50051}
            initialDelaySeconds: 10
            periodSeconds: 20
          volumeMounts: [{name: store, mountPath: /data}]
      terminationGracePeriodSeconds: 30  # the server gives streams 10 s on SIGTERM
  volumeClaimTemplates:
    - metadata: {name: store}
      spec:
        accessModes: [ReadWriteOnce]
        resources: {requests: {storage: 20Gi}}
