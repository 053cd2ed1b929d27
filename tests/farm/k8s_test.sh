#!/usr/bin/env bash
# The Kubernetes Indexed Job of scripts/k8s/flight-job.yaml against the Job API's fields
# (tests/farm/k8s_manifest_check.py, with the official Python client's models from Debian's
# python3-kubernetes, installed when missing), and the checker against broken copies of it (an
# unknown field, a string for an integer, a shard count that is not completions), which it must
# refuse. Exit 0 pass, 1 fail, 77 skip (the client cannot be installed).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
manifest=$root/scripts/k8s/flight-job.yaml
check=$root/tests/farm/k8s_manifest_check.py

# A Python that imports the client: the one on PATH, else Debian's (the package installs there).
find_python() {
  local p
  for p in python3 /usr/bin/python3; do
    if command -v "$p" >/dev/null 2>&1 && "$p" -c 'import kubernetes, yaml' 2>/dev/null; then
      echo "$p"
      return
    fi
  done
}
py=$(find_python)
if [ -z "$py" ]; then
  if [ "$(id -u)" -ne 0 ] && ! { command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; }; then
    echo "SKIP: python3-kubernetes is missing and cannot be installed (not root, no passwordless sudo)" >&2
    exit 77
  fi
  "$root/scripts/install-deps.sh" python3-kubernetes python3-yaml ||
    { echo "SKIP: python3-kubernetes could not be installed with apt" >&2; exit 77; }
  py=$(find_python)
  [ -n "$py" ] || { echo "SKIP: no Python imports the kubernetes client after installing python3-kubernetes" >&2; exit 77; }
fi

"$py" "$check" "$manifest"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
refused() {  # refused NAME SED-EXPRESSION MESSAGE-FRAGMENT
  sed "$2" "$manifest" >"$tmp/$1.yaml"
  if cmp -s "$manifest" "$tmp/$1.yaml"; then echo "FAIL: the edit '$2' changed nothing" >&2; exit 1; fi
  local code=0
  "$py" "$check" "$tmp/$1.yaml" 2>"$tmp/$1.err" >/dev/null || code=$?
  if [ "$code" -ne 1 ] || ! grep -q -- "$3" "$tmp/$1.err"; then
    echo "FAIL: the checker did not refuse $1 (exit $code): $(cat "$tmp/$1.err")" >&2
    exit 1
  fi
}
refused unknown-field 's/completionMode: Indexed/completionMod: Indexed/' "unknown field 'completionMod'"
refused string-integer 's/completions: 16/completions: "16"/' "expected int"
refused shard-count 's|INDEX}/16"|INDEX}/8"|' "but completions 16"
refused missing-name '/- name: render/{s/- name: render/- image: registry.example.org\/skyrender:0.1.0/;n;d}' "must not be"
echo "k8s_test: the manifest is a valid Indexed Job; four broken copies refused"
