# One `ov9d render single` job as a Kubernetes Indexed Job: pod i renders work unit i of N
# (JOB_COMPLETION_INDEX) into /data/work/unit_i on a shared ReadWriteMany volume. A pod that
# fails is retried by Kubernetes and resumes its unit (units are idempotent). Then merge.yaml.
# UNTESTED HERE: no Kubernetes cluster was reachable when this was written; the ov9d side
# (--unit i/N, merge) is tested, on Slurm, by ctest slurm.array_job. See README.md beside it.
apiVersion: batch/v1
kind: Job
metadata:
  name: ov9d-render-single
spec:
  completionMode: Indexed
  completions: 64          # N, the number of units; must equal UNITS below
  parallelism: 16          # pods at once
  backoffLimitPerIndex: 3  # Kubernetes >= 1.29; on older clusters use backoffLimit
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: render
          image: registry.example.org/ov9d:latest  # built from the Dockerfile beside this file
          command: ["/bin/sh", "-c"]
          args:
            - >-
              exec ov9d render single --objects /data/objects
              --recipe /opt/ov9d/scenes/oo3d9d_single.json --annotations /data/annotations
              --unit "${JOB_COMPLETION_INDEX}/${UNITS}" --jobs "${CPUS}"
              --out "/data/work/unit_${JOB_COMPLETION_INDEX}"
          env:
            - name: UNITS
              value: "64"
            - name: CPUS
              value: "8"
          resources:
            requests: {cpu: "8", memory: 8Gi}
            limits: {cpu: "8", memory: 8Gi}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: ov9d-data}
