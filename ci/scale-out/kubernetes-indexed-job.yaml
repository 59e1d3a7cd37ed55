# One certification on Kubernetes as an Indexed Job, one pod per shard (docs/scale-out.md).
# The volume `fbverify-work` (a ReadWriteMany claim) holds the model, URDF and gains, and the
# jobs/ folder written by
#   fbverify plan-shards my-gains.yaml --shards 50 --pieces 200 --max-boxes 2000000 --out jobs
# The image is any Debian 12 image with fbverify installed (the .deb of docs/install.md).
# When the Job completes, run the merge (the second document) and then `fbverify check`.
apiVersion: batch/v1
kind: Job
metadata:
  name: fbverify-shards
spec:
  completionMode: Indexed
  completions: 50        # = --shards
  parallelism: 50        # pods at a time
  backoffLimitPerIndex: 2  # a failed shard is retried alone (Kubernetes >= 1.29)
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: registry.example.com/fbverify:0.2.0
          workingDir: /work
          command: ["sh", "-c"]
          args:
            - mkdir -p parts &&
              fbverify run-shard jobs/shard-$JOB_COMPLETION_INDEX.json
              --out parts/shard-$JOB_COMPLETION_INDEX.part.json --threads 2
          resources:
            requests: { cpu: "2", memory: 2Gi }
          volumeMounts:
            - { name: work, mountPath: /work }
      volumes:
        - name: work
          persistentVolumeClaim: { claimName: fbverify-work }
---
apiVersion: batch/v1
kind: Job
metadata:
  name: fbverify-merge
spec:
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: registry.example.com/fbverify:0.2.0
          workingDir: /work
          command: ["sh", "-c"]
          args:
            - fbverify merge parts/*.part.json --cert my.cert.json --report my.html --junit my.xml &&
              fbverify check my.cert.json
          volumeMounts:
            - { name: work, mountPath: /work }
      volumes:
        - name: work
          persistentVolumeClaim: { claimName: fbverify-work }
