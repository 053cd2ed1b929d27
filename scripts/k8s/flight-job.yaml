# A flight rendered by a Kubernetes Indexed Job: pod I (JOB_COMPLETION_INDEX = 0 .. completions-1)
# renders `skyrender render --shard I/N --resume` into one shared volume, N = completions = 16.
# A retried pod (backoffLimit) resumes after the frames its shard already has. SIGTERM (pod
# deletion, eviction, the deadline) makes skyrender finish the frame it is on and exit 143 within
# the grace period; `exec` makes skyrender the container's PID 1 so that it receives the signal.
# Change N in both places (completions and the --shard argument) together; the image, the
# ConfigMap of scenes and the volume claim are the site's. Checked against the Job API's fields by
# tests/farm/k8s_test.sh (docs/pipeline.md, "Kubernetes indexed Job").
apiVersion: batch/v1
kind: Job
metadata:
  name: skyrender-flight
spec:
  completionMode: Indexed
  completions: 16
  parallelism: 8
  backoffLimit: 32
  template:
    spec:
      restartPolicy: OnFailure
      terminationGracePeriodSeconds: 120
      containers:
        - name: render
          image: registry.example.org/skyrender:0.1.0
          command: ["/bin/sh", "-c"]
          args:
            - exec skyrender render /scenes/flight.yaml --shard "${JOB_COMPLETION_INDEX}/16"
              --threads 4 --out /out/flight --resume
          resources:
            requests: {cpu: "4", memory: 4Gi}
            limits: {cpu: "4", memory: 8Gi}
          volumeMounts:
            - {name: scenes, mountPath: /scenes, readOnly: true}
            - {name: out, mountPath: /out}
      volumes:
        - name: scenes
          configMap: {name: skyrender-scenes}
        - name: out
          persistentVolumeClaim: {claimName: skyrender-out}
