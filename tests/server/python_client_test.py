#!/usr/bin/env python3
"""A Python client of grasp_server, from proto/ unchanged.

Starts grasp_server on 127.0.0.1:0 (reads the bound port from its first
stdout line), generates the grasp.v1 stubs with proto/gen-python.sh into a
temporary directory, calls Analyze on a
small synthetic grid (and two bad requests, decoding their google.rpc.Status
details: a BadRequest field violation), GetServerInfo and the standard
health service, then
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
import signal
import subprocess
import sys
import tempfile
import threading
import unittest

ARGS = None
MAX_POINTS = 2000  # the server's limit: the 1600-point grid passes, 2500 do not


def generate_stubs(proto_dir, out_dir):
    """grasp_pb2 and grasp_pb2_grpc generated from proto/ into out_dir.

    With proto/gen-python.sh, the documented command for Python users
    (Debian's protoc and grpc_python_plugin: python3-grpc-tools bundles a
    protoc that predates proto3 `optional`).
    """
    subprocess.run([os.path.join(proto_dir, "gen-python.sh"), out_dir], check=True,
                   stdout=subprocess.DEVNULL)
    sys.path.insert(0, out_dir)
    return (importlib.import_module("grasp.v1.grasp_pb2"),
            importlib.import_module("grasp.v1.grasp_pb2_grpc"))


def status_details(error):
    """google.rpc.Status from a failed call's grpc-status-details-bin trailer.

    grpcio-status (which does this) is not in Debian 12; the messages are
    the project's own wire-compatible copies (proto/google/rpc).
    """
    status_pb2 = importlib.import_module("google.rpc.status_pb2")
    for key, value in error.trailing_metadata() or ():
        if key == "grpc-status-details-bin":
            status = status_pb2.Status()
            status.ParseFromString(value)
            return status
    return None


def start_server(binary, log):
    """grasp_server on a free loopback port; its logs go to the file `log`."""
    server = subprocess.Popen(
        [binary, "--listen", "127.0.0.1:0", "--workers", "1", "--max-points", str(MAX_POINTS)],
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

                    # A cloud beyond the server's limit: FAILED_PRECONDITION (never worth
                    # retrying unchanged) with a BadRequest field violation naming it.
                    error_details_pb2 = importlib.import_module("google.rpc.error_details_pb2")
                    with self.assertRaises(grpc.RpcError) as big:
                        stub.Analyze(pb2.AnalyzeRequest(cloud=wavy_grid(pb2, 50, 50)), timeout=10)
                    self.assertEqual(big.exception.code(), grpc.StatusCode.FAILED_PRECONDITION)
                    status = status_details(big.exception)
                    self.assertIsNotNone(status, "no grpc-status-details-bin trailer")
                    self.assertEqual(status.code, grpc.StatusCode.FAILED_PRECONDITION.value[0])
                    self.assertEqual(status.message, big.exception.details())
                    self.assertEqual(len(status.details), 1)
                    bad_request = error_details_pb2.BadRequest()
                    self.assertTrue(status.details[0].Unpack(bad_request))
                    self.assertEqual(status.details[0].type_url,
                                     "type.googleapis.com/google.rpc.BadRequest")
                    self.assertEqual([v.field for v in bad_request.field_violations], ["cloud"])
                    self.assertIn("2500 points", bad_request.field_violations[0].description)
                    # A bad field: INVALID_ARGUMENT naming it the same way.
                    bad_radius = pb2.AnalyzeRequest(cloud=wavy_grid(pb2, 10, 10))
                    bad_radius.discriminator.hook_radius_m = -1
                    with self.assertRaises(grpc.RpcError) as bad:
                        stub.Analyze(bad_radius, timeout=10)
                    self.assertEqual(bad.exception.code(), grpc.StatusCode.INVALID_ARGUMENT)
                    bad_request = error_details_pb2.BadRequest()
                    self.assertTrue(status_details(bad.exception).details[0].Unpack(bad_request))
                    self.assertEqual(bad_request.field_violations[0].field,
                                     "discriminator.hook_radius_m")

                    info = stub.GetServerInfo(pb2.GetServerInfoRequest(), timeout=10)
                    self.assertEqual(info.worker_threads, 1)
                    self.assertEqual(info.max_points, MAX_POINTS)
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
