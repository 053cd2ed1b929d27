"""Checks a Kubernetes Job manifest against the Job API's fields, as the official Python client
(python3-kubernetes) describes them: every key must be a field of its object (camelCase, as in
the API), every value of the field's type (objects, lists, maps, strings, integers, booleans,
quantities), every required field present (the client's models refuse a missing one). Then what
a skyrender flight needs of it: an Indexed Job whose pods each render `--shard
${JOB_COMPLETION_INDEX}/N --resume` with N = completions, restartPolicy OnFailure or Never (an
Indexed Job's rule), parallelism <= completions, skyrender exec'd (PID 1, so that it gets SIGTERM).

Usage: python3 k8s_manifest_check.py MANIFEST.yaml. Exit 0 valid, 1 invalid (the reasons on
stderr), 77 when the kubernetes client or PyYAML is missing (a skip)."""
import re
import sys

try:
    import yaml
    from kubernetes import client
    from kubernetes.client.api_client import ApiClient
except ImportError as e:  # pragma: no cover
    print(f"SKIP: {e.name} is not importable by {sys.executable} (apt-get install python3-kubernetes)",
          file=sys.stderr)
    sys.exit(77)

errors = []


def error(path, message):
    errors.append(f"{path}: {message}")


PRIMITIVES = {"str": str, "int": int, "bool": bool, "float": (int, float), "datetime": str,
              "date": str}


def check(value, type_name, path):
    """value (parsed YAML) against the client's type name: 'V1JobSpec', 'list[V1Container]',
    'dict(str, str)', 'str', 'int', 'bool', 'object'."""
    m = re.fullmatch(r"list\[(.+)\]", type_name)
    if m:
        if not isinstance(value, list):
            return error(path, f"expected a list ({type_name}), found {type(value).__name__}")
        for i, v in enumerate(value):
            check(v, m.group(1), f"{path}[{i}]")
        return
    m = re.fullmatch(r"dict\(([^,]+), (.+)\)", type_name)
    if m:
        if not isinstance(value, dict):
            return error(path, f"expected a map ({type_name}), found {type(value).__name__}")
        for k, v in value.items():
            check(v, m.group(2), f"{path}.{k}")
        return
    if type_name == "object":  # quantities (int or string) and free-form values
        return
    if type_name in PRIMITIVES:
        ok = isinstance(value, PRIMITIVES[type_name])
        if type_name in ("int", "float") and isinstance(value, bool):
            ok = False
        if not ok:
            error(path, f"expected {type_name}, found {type(value).__name__} {value!r}")
        return
    model = getattr(client, type_name, None)
    if model is None:
        return error(path, f"the client knows no type {type_name}")
    if not isinstance(value, dict):
        return error(path, f"expected an object ({type_name}), found {type(value).__name__}")
    by_json = {json_key: attr for attr, json_key in model.attribute_map.items()}
    for key, v in value.items():
        if key not in by_json:
            error(path, f"unknown field '{key}' of {type_name} (fields: {', '.join(sorted(by_json))})")
            continue
        check(v, model.openapi_types[by_json[key]], f"{path}.{key}")


def main():
    if len(sys.argv) != 2:
        print("usage: k8s_manifest_check.py MANIFEST.yaml", file=sys.stderr)
        return 2
    with open(sys.argv[1]) as f:
        docs = [d for d in yaml.safe_load_all(f) if d is not None]
    if len(docs) != 1:
        print(f"{sys.argv[1]}: expected one document, found {len(docs)}", file=sys.stderr)
        return 1
    doc = docs[0]
    if doc.get("apiVersion") != "batch/v1" or doc.get("kind") != "Job":
        error("$", f"expected apiVersion batch/v1, kind Job; found {doc.get('apiVersion')} {doc.get('kind')}")
    check(doc, "V1Job", "$")
    if not errors:
        # The client's models refuse missing required fields (containers, a container's name, ...).
        try:
            ApiClient()._ApiClient__deserialize(doc, "V1Job")
        except (ValueError, TypeError) as e:
            error("$", f"refused by the client's V1Job model: {e}")
    if not errors:
        spec = doc["spec"]
        pod = spec["template"]["spec"]
        n = spec.get("completions")
        if spec.get("completionMode") != "Indexed":
            error("$.spec.completionMode", "must be Indexed (each pod gets JOB_COMPLETION_INDEX)")
        if not isinstance(n, int) or n < 1:
            error("$.spec.completions", "must be the shard count N >= 1")
        if pod.get("restartPolicy") not in ("OnFailure", "Never"):
            error("$.spec.template.spec.restartPolicy", "an Indexed Job needs OnFailure or Never")
        if spec.get("parallelism", 1) > (n or 0):
            error("$.spec.parallelism", f"{spec.get('parallelism')} pods at once for {n} shards")
        containers = pod["containers"]
        if len(containers) != 1:
            error("$.spec.template.spec.containers", "one container, skyrender")
        else:
            line = " ".join(containers[0].get("command", []) + containers[0].get("args", []))
            m = re.search(r'--shard "?\$\{?JOB_COMPLETION_INDEX\}?/(\d+)"?', line)
            if not m:
                error("$.spec.template.spec.containers[0]", "no --shard ${JOB_COMPLETION_INDEX}/N")
            elif int(m.group(1)) != n:
                error("$.spec.template.spec.containers[0]", f"--shard .../{m.group(1)} but completions {n}")
            if "--resume" not in line:
                error("$.spec.template.spec.containers[0]", "no --resume: a retried pod would render its shard again")
            if not re.search(r"(^|\s|-c\s)exec skyrender render ", line):
                error("$.spec.template.spec.containers[0]", "skyrender not exec'd: it would not be PID 1 and get SIGTERM")
    for e in errors:
        print(f"{sys.argv[1]}: {e}", file=sys.stderr)
    if errors:
        return 1
    print(f"{sys.argv[1]}: a valid batch/v1 Job (kubernetes client {client.__version__ if hasattr(client, '__version__') else ''}): "
          f"Indexed, {doc['spec']['completions']} shards, {doc['spec'].get('parallelism', 1)} at once")
    return 0


if __name__ == "__main__":
    sys.exit(main())
