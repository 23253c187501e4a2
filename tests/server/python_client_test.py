#!/usr/bin/env python3
"""A Python client of grasp_server, from proto/ unchanged.

Starts grasp_server on 127.0.0.1:0 (reads the bound port from its first
stdout line), generates the grasp.v1 stubs with grpc_tools.protoc into a
temporary directory (falling back to Debian's protoc and grpc_python_plugin
where grpc_tools is too old for proto3 `optional`), calls Analyze on a
small synthetic grid, GetServerInfo and the standard health service, then
stops the server with SIGTERM and checks that it exits 0.

The health check is a generic unary call with hand-encoded messages, since
Debian's python3-grpcio ships no grpc_health module:
HealthCheckRequest{service=""} is b"" and HealthCheckResponse{status=SERVING}
is b"\\x08\\x01".

Usage: python_client_test.py --server PATH/grasp_server --proto-dir PATH/proto
"""

import argparse
import importlib
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import unittest

ARGS = None


def generate_stubs(proto_dir, out_dir):
    """grasp_pb2 and grasp_pb2_grpc generated from proto/ into out_dir.

    `python3 -m grpc_tools.protoc` first. Debian 12's python3-grpc-tools
    bundles libprotoc 3.5.1, which predates proto3 `optional` (grasp.proto
    uses it), so when that fails the same stubs are made with Debian's
    protoc 3.21 and grpc_python_plugin (protobuf-compiler,
    protobuf-compiler-grpc), which match python3-protobuf 3.21 and
    python3-grpcio 1.51.
    """
    proto = os.path.join(proto_dir, "grasp", "v1", "grasp.proto")
    common = ["-I" + proto_dir, "--python_out=" + out_dir, "--grpc_python_out=" + out_dir, proto]
    tools = subprocess.run([sys.executable, "-m", "grpc_tools.protoc"] + common,
                           capture_output=True, text=True)
    if tools.returncode != 0:
        protoc, plugin = shutil.which("protoc"), shutil.which("grpc_python_plugin")
        if not protoc or not plugin:
            raise RuntimeError("grpc_tools.protoc failed and protoc/grpc_python_plugin are "
                               "missing:\n" + tools.stderr)
        print("grpc_tools.protoc cannot compile grasp.proto (%s); using %s and %s"
              % (tools.stderr.strip().splitlines()[-1] if tools.stderr.strip() else "?",
                 protoc, plugin), file=sys.stderr)
        subprocess.run([protoc, "--plugin=protoc-gen-grpc_python=" + plugin] + common,
                       check=True)
    sys.path.insert(0, out_dir)
    return (importlib.import_module("grasp.v1.grasp_pb2"),
            importlib.import_module("grasp.v1.grasp_pb2_grpc"))


def start_server(binary, log):
    """grasp_server on a free loopback port; its logs go to the file `log`."""
    server = subprocess.Popen(
        [binary, "--listen", "127.0.0.1:0", "--workers", "1"],
        stdout=subprocess.PIPE, stderr=log, text=True)
    # The first line, with a bound on the wait.
    line = []
    reader = threading.Thread(target=lambda: line.append(server.stdout.readline()))
    reader.start()
    reader.join(20)
    if not line or not line[0].startswith("listening on "):
        server.kill()
        server.wait()
        log.seek(0)
        raise RuntimeError("grasp_server did not report its address (%r); stderr:\n%s"
                           % (line, log.read()))
    return server, line[0].strip()[len("listening on "):]


def wavy_grid(pb2, nx=40, ny=40, spacing=4e-6):
    """An organized grid of a sine wall along y: grooves a hook can catch."""
    cloud = pb2.PointCloud(width=nx, height=ny)
    for j in range(ny):
        for i in range(nx):
            x = (i - (nx - 1) / 2) * spacing
            y = (j - (ny - 1) / 2) * spacing
            z = 30e-6 * math.sin(2 * math.pi * y / 80e-6) + 5e-6 * math.sin(2 * math.pi * x / 60e-6)
            cloud.xyz_f64.extend([x, y, z])
    return cloud


class PythonClientTest(unittest.TestCase):

    def test_analyze_health_and_clean_shutdown(self):
        import grpc

        with tempfile.TemporaryDirectory() as out_dir, \
                tempfile.TemporaryFile("w+") as log:
            pb2, pb2_grpc = generate_stubs(ARGS.proto_dir, out_dir)
            server, address = start_server(ARGS.server, log)
            try:
                with grpc.insecure_channel(address) as channel:
                    stub = pb2_grpc.GraspPlannerStub(channel)

                    request = pb2.AnalyzeRequest(cloud=wavy_grid(pb2))
                    request.discriminator.hook_radius_m = 10e-6
                    request.discriminator.theta_min_deg = 30
                    request.discriminator.drag_directions.add(x=0, y=-1, z=0)
                    request.discriminator.drag_directions.add(x=0, y=1, z=0)
                    response = stub.Analyze(request, timeout=60)
                    self.assertEqual(response.points_received, 1600)
                    self.assertEqual(response.points_analysed, 1600)
                    self.assertEqual(response.organized_width, 40)
                    self.assertEqual(len(response.directions), 2)
                    self.assertGreater(response.contactable_triangle_count, 0)
                    self.assertAlmostEqual(response.effective.theta_min_deg, 30)
                    total = 0
                    for d in response.directions:
                        indices = list(d.graspable_point_indices)
                        self.assertEqual(len(indices), d.graspable_point_count)
                        self.assertEqual(indices, sorted(indices))
                        self.assertTrue(all(0 <= k < 1600 for k in indices))
                        total += d.graspable_point_count
                    self.assertGreater(total, 0)
                    self.assertGreater(response.timings.total_s, 0)

                    with self.assertRaises(grpc.RpcError) as bad:
                        stub.Analyze(pb2.AnalyzeRequest(), timeout=10)
                    self.assertEqual(bad.exception.code(), grpc.StatusCode.INVALID_ARGUMENT)
                    self.assertIn("cloud", bad.exception.details())

                    info = stub.GetServerInfo(pb2.GetServerInfoRequest(), timeout=10)
                    self.assertEqual(info.worker_threads, 1)
                    self.assertEqual(info.max_points, 5000000)
                    self.assertFalse(info.auth_required)

                    check = channel.unary_unary(
                        "/grpc.health.v1.Health/Check",
                        request_serializer=lambda b: b,
                        response_deserializer=lambda b: b)
                    self.assertEqual(check(b"", timeout=10), b"\x08\x01")  # SERVING
            finally:
                server.send_signal(signal.SIGTERM)
                try:
                    code = server.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    server.kill()
                    code = None
                log.seek(0)
                logs = log.read()
            self.assertEqual(code, 0, "grasp_server exit code; stderr:\n" + logs)
            self.assertIn("rpc=Analyze", logs)


def main():
    global ARGS
    parser = argparse.ArgumentParser()
    parser.add_argument("--server", required=True)
    parser.add_argument("--proto-dir", required=True)
    ARGS, rest = parser.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)


if __name__ == "__main__":
    main()
