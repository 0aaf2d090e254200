# murk servers on Kubernetes: a Deployment, its store volume, and a headless
# Service. Each replica keeps its own store; volumes are content-addressed, so
# a replica that lacks a volume simply solves it. The headless Service gives
# the campaign client every replica's address (murk-track --servers-from-dns),
# and the client keeps each sequence (create, watch, render) on one replica.
#   kubectl apply -f docker/k8s/deployment.yaml -f docker/k8s/campaign-job.yaml
apiVersion: apps/v1
kind: Deployment
metadata:
  name: murk-server
  labels: {app: murk-server}
spec:
  # One replica owns the persistent store below. To scale out, raise replicas
  # and switch the store to the emptyDir shown (a per-pod cache, re-solved on
  # demand), or use server-statefulset.yaml for a persistent store per replica.
  replicas: 1
  strategy: {type: Recreate}  # the store volume is ReadWriteOnce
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
      volumes:
        - name: store
          persistentVolumeClaim: {claimName: murk-store}
          # emptyDir: {sizeLimit: 20Gi}   # for replicas > 1
---
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: murk-store
spec:
  accessModes: [ReadWriteOnce]
  resources: {requests: {storage: 20Gi}}
---
apiVersion: v1
kind: Service
metadata:
  name: murk-server
spec:
  clusterIP: None  # headless: DNS returns every replica
  selector: {app: murk-server}
  ports: [{name: grpc, port: 50051, targetPort: grpc}]
