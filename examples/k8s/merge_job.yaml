# After every index of render_single_job.yaml succeeded (`kubectl wait --for=condition=complete
# job/ov9d-render-single`): the units into one dataset, then verified. UNTESTED HERE (README.md).
# Shards can also be written from the units without this merge: `ov9d shard --units ...`.
apiVersion: batch/v1
kind: Job
metadata:
  name: ov9d-merge
spec:
  backoffLimit: 1
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: registry.example.org/ov9d:latest
          command: ["/bin/sh", "-c"]
          args:
            - >-
              ov9d merge $(seq -f '/data/work/unit_%g' 0 63) --out /data/oo3d9d_single &&
              ov9d check /data/oo3d9d_single
          resources:
            requests: {cpu: "4", memory: 8Gi}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: ov9d-data}
