#!/usr/bin/env python3
"""grasp_server's /metrics read by Prometheus's own parser.

Starts grasp_server with --metrics-listen 127.0.0.1:0 (the bound ports from
its first two stdout lines), makes a known set of calls with a Python gRPC
client (stubs from proto/gen-python.sh, as python_client_test.py), scrapes
http://HOST:PORT/metrics and parses it with
prometheus_client.parser.text_string_to_metric_families (Debian's
python3-prometheus-client): every family must parse with its type and help,
every histogram be cumulative with +Inf equal to _count, and the counters
equal the calls made.

Usage: metrics_python_test.py --server PATH/grasp_server --proto-dir PATH/proto
"""

import argparse
import os
import signal
import subprocess
import sys
import tempfile
import threading
import unittest
import urllib.error
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from python_client_test import generate_stubs, wavy_grid  # noqa: E402

ARGS = None
MAX_POINTS = 2000  # the 1600-point grid passes, 2500 points are over the limit

# Family name (as the parser names it: counters without _total) -> type.
EXPECTED_FAMILIES = {
    "clawplan_build_info": "gauge",
    "clawplan_requests": "counter",
    "clawplan_refusals": "counter",
    "clawplan_request_duration_seconds": "histogram",
    "clawplan_stage_duration_seconds": "histogram",
    "clawplan_points_received": "counter",
    "clawplan_points_analysed": "counter",
    "clawplan_analyses_in_flight": "gauge",
    "clawplan_requests_queued": "gauge",
    "clawplan_workers": "gauge",
    "clawplan_queue_capacity": "gauge",
    "clawplan_compute_threads": "gauge",
    "clawplan_compute_threads_lent": "gauge",
}


def start_server(binary, log):
    """grasp_server on free loopback ports: (process, gRPC address, metrics URL)."""
    server = subprocess.Popen(
        [binary, "--listen", "127.0.0.1:0", "--metrics-listen", "127.0.0.1:0",
         "--workers", "1", "--max-points", str(MAX_POINTS)],
        stdout=subprocess.PIPE, stderr=log, text=True)
    lines = []
    reader = threading.Thread(target=lambda: lines.extend(
        [server.stdout.readline(), server.stdout.readline()]))
    reader.start()
    reader.join(20)
    if (len(lines) != 2 or not lines[0].startswith("listening on ")
            or not lines[1].startswith("metrics on http://")):
        server.kill()
        server.wait()
        log.seek(0)
        raise RuntimeError("grasp_server did not report its addresses (%r); stderr:\n%s"
                           % (lines, log.read()))
    return (server, lines[0].strip()[len("listening on "):],
            lines[1].strip()[len("metrics on "):])


def scrape(url):
    with urllib.request.urlopen(url, timeout=10) as answer:
        content_type = answer.headers.get("Content-Type", "")
        return content_type, answer.read().decode("utf-8")


def parse(text):
    """{family name: Metric} with Prometheus's own parser (raises on bad text)."""
    from prometheus_client.parser import text_string_to_metric_families
    return {family.name: family for family in text_string_to_metric_families(text)}


def value(families, family, sample_name, **labels):
    """The one sample `sample_name` of `family` with exactly `labels`."""
    found = [s.value for s in families[family].samples
             if s.name == sample_name and s.labels == labels]
    if len(found) != 1:
        raise AssertionError("%s%r: %d samples" % (sample_name, labels, len(found)))
    return found[0]


class MetricsPythonTest(unittest.TestCase):

    def check_format(self, families):
        for name, kind in EXPECTED_FAMILIES.items():
            self.assertIn(name, families, "family %s missing" % name)
            self.assertEqual(families[name].type, kind, name)
            self.assertTrue(families[name].documentation, "%s has no help" % name)
        for name, family in families.items():
            # Ours, and the Exposer's own (scrapes, bytes, latency).
            self.assertTrue(name.startswith("clawplan_") or name.startswith("exposer_"), name)
            if family.type != "histogram":
                continue
            series = {}
            for s in family.samples:
                key = tuple(sorted((k, v) for k, v in s.labels.items() if k != "le"))
                series.setdefault(key, {"buckets": []})
                if s.name.endswith("_bucket"):
                    series[key]["buckets"].append((float(s.labels["le"]), s.value))
                elif s.name.endswith("_count"):
                    series[key]["count"] = s.value
                elif s.name.endswith("_sum"):
                    series[key]["sum"] = s.value
            for key, h in series.items():
                bounds = [b for b, _ in h["buckets"]]
                counts = [c for _, c in h["buckets"]]
                self.assertEqual(bounds, sorted(bounds), key)
                self.assertEqual(bounds[-1], float("inf"), key)
                self.assertEqual(counts, sorted(counts), "%s %s: not cumulative" % (name, key))
                self.assertEqual(counts[-1], h["count"], key)
                self.assertGreaterEqual(h["sum"], 0, key)

    def test_scraped_text_parses_and_counts_the_calls(self):
        import grpc

        with tempfile.TemporaryDirectory() as out_dir, \
                tempfile.TemporaryFile("w+") as log:
            pb2, pb2_grpc = generate_stubs(ARGS.proto_dir, out_dir)
            server, address, url = start_server(ARGS.server, log)
            try:
                content_type, text = scrape(url)
                # prometheus-cpp sends "text/plain; charset=utf-8": the text format 0.0.4.
                self.assertTrue(content_type.startswith("text/plain"), content_type)
                before = parse(text)
                self.check_format(before)
                self.assertEqual(sum(s.value for s in before["clawplan_requests"].samples), 0)

                analysed = 0
                with grpc.insecure_channel(address) as channel:
                    stub = pb2_grpc.GraspPlannerStub(channel)
                    request = pb2.AnalyzeRequest(cloud=wavy_grid(pb2))
                    request.discriminator.hook_radius_m = 10e-6
                    for _ in range(2):
                        analysed += stub.Analyze(request, timeout=60).points_analysed
                    with self.assertRaises(grpc.RpcError) as bad:
                        stub.Analyze(pb2.AnalyzeRequest(), timeout=10)
                    self.assertEqual(bad.exception.code(), grpc.StatusCode.INVALID_ARGUMENT)
                    with self.assertRaises(grpc.RpcError) as big:
                        stub.Analyze(pb2.AnalyzeRequest(cloud=wavy_grid(pb2, 50, 50)), timeout=10)
                    self.assertEqual(big.exception.code(), grpc.StatusCode.FAILED_PRECONDITION)
                    stub.GetServerInfo(pb2.GetServerInfoRequest(), timeout=10)
                self.assertEqual(analysed, 2 * 1600)

                after = parse(scrape(url)[1])
                self.check_format(after)

                def requests(method, code):
                    return value(after, "clawplan_requests", "clawplan_requests_total",
                                 method=method, code=code)

                self.assertEqual(requests("Analyze", "OK"), 2)
                self.assertEqual(requests("Analyze", "INVALID_ARGUMENT"), 1)
                self.assertEqual(requests("Analyze", "FAILED_PRECONDITION"), 1)
                self.assertEqual(requests("GetServerInfo", "OK"), 1)
                self.assertEqual(sum(s.value for s in after["clawplan_requests"].samples), 5)
                for reason, n in (("limit", 1), ("busy", 0), ("shutdown", 0), ("auth", 0)):
                    self.assertEqual(value(after, "clawplan_refusals", "clawplan_refusals_total",
                                           reason=reason), n, reason)
                self.assertEqual(value(after, "clawplan_points_analysed",
                                       "clawplan_points_analysed_total"), analysed)
                # 2 x 1600, the empty request (0) and the 2500 over the limit.
                self.assertEqual(value(after, "clawplan_points_received",
                                       "clawplan_points_received_total"), 2 * 1600 + 2500)
                self.assertEqual(value(after, "clawplan_request_duration_seconds",
                                       "clawplan_request_duration_seconds_count",
                                       method="Analyze"), 4)
                self.assertEqual(value(after, "clawplan_stage_duration_seconds",
                                       "clawplan_stage_duration_seconds_count",
                                       stage="encode"), 2)
                self.assertEqual(value(after, "clawplan_analyses_in_flight",
                                       "clawplan_analyses_in_flight"), 0)
                self.assertEqual(value(after, "clawplan_workers", "clawplan_workers"), 1)
                info = [s for s in after["clawplan_build_info"].samples]
                self.assertEqual(len(info), 1)
                self.assertEqual(info[0].value, 1)
                self.assertRegex(info[0].labels.get("version", ""), r"^\d+\.\d+\.\d+$")

                with self.assertRaises(urllib.error.HTTPError) as missing:
                    scrape(url[:-len("/metrics")] + "/")
                self.assertEqual(missing.exception.code, 404)
                missing.exception.close()
            finally:
                server.send_signal(signal.SIGTERM)
                try:
                    code = server.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    server.kill()
                    code = None
                server.stdout.close()
                log.seek(0)
                logs = log.read()
            self.assertEqual(code, 0, "grasp_server exit code; stderr:\n" + logs)


def main():
    global ARGS
    parser = argparse.ArgumentParser()
    parser.add_argument("--server", required=True)
    parser.add_argument("--proto-dir", required=True)
    ARGS, rest = parser.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)


if __name__ == "__main__":
    main()
