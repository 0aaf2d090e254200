# One campaign against every replica; the Job fails when detection falls below the threshold.
apiVersion: batch/v1
kind: Job
metadata:
  name: murk-campaign
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: campaign
          image: murk:latest
          command: ["murk-track"]
          args: ["campaign", "/opt/murk/share/murk/scenes/campaigns/example.yaml",
                 "--servers-from-dns", "murk-server:50051",
                 "--min-detection-rate", "0.6", "-o", "/reports/example"]
          volumeMounts: [{name: reports, mountPath: /reports}]
      volumes:
        - name: reports
          persistentVolumeClaim: {claimName: murk-reports}
---
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: murk-reports
spec:
  accessModes: [ReadWriteOnce]
  resources: {requests: {storage: 5Gi}}
