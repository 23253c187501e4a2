#!/usr/bin/env bash
# Generates the Python stubs of grasp.v1 (and the google.rpc error details
# it uses) from this folder, unchanged, into OUT_DIR:
#
#   proto/gen-python.sh OUT_DIR
#   PYTHONPATH=OUT_DIR python3 -c 'from grasp.v1 import grasp_pb2, grasp_pb2_grpc'
#
# On Debian 12 it uses protoc from protobuf-compiler (3.21, matching
# python3-protobuf) and grpc_python_plugin from protobuf-compiler-grpc
# (matching python3-grpcio 1.51): python3-grpc-tools bundles protoc 3.5,
# which predates proto3 `optional` that grasp.proto uses.
# tests/server/python_client_test.py generates its stubs with this script.
set -euo pipefail

if [[ $# -ne 1 ]]; then
  echo "usage: $0 OUT_DIR" >&2
  exit 2
fi
out="$1"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
protoc="$(command -v protoc || true)"
plugin="$(command -v grpc_python_plugin || true)"
if [[ -z "$protoc" || -z "$plugin" ]]; then
  echo "$0: needs protoc and grpc_python_plugin (apt-get install protobuf-compiler" \
       "protobuf-compiler-grpc)" >&2
  exit 1
fi
mkdir -p "$out"
"$protoc" -I "$here" --python_out="$out" --grpc_python_out="$out" \
  --plugin=protoc-gen-grpc_python="$plugin" \
  "$here/grasp/v1/grasp.proto" "$here/google/rpc/status.proto" \
  "$here/google/rpc/error_details.proto"
echo "wrote the grasp.v1 and google.rpc stubs to $out"
