#!/usr/bin/python3
"""Writes the committed seed corpora of tests/fuzz/corpus/<target>/.

Run from anywhere: /usr/bin/python3 tests/fuzz/make_seeds.py
Needs Debian's python3-protobuf and /usr/bin/protoc (the request seeds are
serialized grasp.v1 messages built from proto/ unchanged). Deterministic:
running it again rewrites the same bytes. Seeds are small valid files and a
few near-valid ones (truncated, wrong counts, odd spacing) so that the
fuzzer starts next to every branch of the parsers.
"""
import os
import random
import struct
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CORPUS = os.path.join(HERE, "corpus")


def write(target, name, data):
    d = os.path.join(CORPUS, target)
    os.makedirs(d, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def grid(nx, ny, spacing, rms, seed):
    rnd = random.Random(seed)
    return [(i * spacing, j * spacing, rnd.gauss(0, rms)) for j in range(ny) for i in range(nx)]


# --------------------------------------------------------------------- PCD
def pcd_header(fields, sizes, types, counts, width, height, data, points=None):
    points = width * height if points is None else points
    return ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
            f"FIELDS {' '.join(fields)}\nSIZE {' '.join(map(str, sizes))}\n"
            f"TYPE {' '.join(types)}\nCOUNT {' '.join(map(str, counts))}\n"
            f"WIDTH {width}\nHEIGHT {height}\nVIEWPOINT 0 0 0 1 0 0 0\n"
            f"POINTS {points}\nDATA {data}\n")


def lzf_literals(raw):
    """A valid LZF stream of literal runs only (control byte 0..31 = run of n+1)."""
    out = bytearray()
    for i in range(0, len(raw), 32):
        chunk = raw[i:i + 32]
        out.append(len(chunk) - 1)
        out += chunk
    return bytes(out)


def lzf_with_backref(raw):
    """Literal of the first 8 bytes, then back-references copying them."""
    assert len(raw) >= 8 and len(raw) % 8 == 0
    out = bytearray([7]) + raw[:8]
    rest = len(raw) - 8
    while rest > 0:
        n = min(rest, 8)  # copy n bytes from 8 back: len-2 in top 3 bits
        out += bytes([((n - 2) << 5) | 0, 7])  # offset 8 -> stored 7
        rest -= n
    return bytes(out)


def seeds_pcd():
    t = "pcd_reader_fuzzer"
    pts = grid(3, 2, 0.001, 0.0002, 1)
    body = "".join(f"{x:.6g} {y:.6g} {z:.6g} 4278190080\n" for x, y, z in pts)
    write(t, "ascii_organized.pcd",
          pcd_header(["x", "y", "z", "rgb"], [4] * 4, ["F", "F", "F", "U"], [1] * 4, 3, 2, "ascii") + body)
    body = "".join(f"{x:.6g} {y:.6g} {z:.6g}\n" for x, y, z in pts)
    write(t, "ascii_nan.pcd",
          pcd_header(["x", "y", "z"], [4] * 3, ["F"] * 3, [1] * 3, 6, 1, "ascii") + body.replace("0 0.001", "nan 0.001", 1))
    # Old-style header without SIZE/TYPE/COUNT, COLUMNS instead of FIELDS.
    write(t, "old_columns.pcd", "VERSION .5\nCOLUMNS x y z\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6\n")
    raw = b"".join(struct.pack("<fffB", x, y, z, 7) + b"\0" * 3 for x, y, z in pts)
    write(t, "binary_f4_pad.pcd",
          pcd_header(["x", "y", "z", "_"], [4, 4, 4, 4], ["F", "F", "F", "U"], [1, 1, 1, 1], 3, 2, "binary").encode() + raw)
    raw = b"".join(struct.pack("<ddd", x, y, z) for x, y, z in pts)
    write(t, "binary_f8.pcd",
          pcd_header(["x", "y", "z"], [8] * 3, ["F"] * 3, [1] * 3, 6, 1, "binary").encode() + raw)
    write(t, "binary_truncated.pcd",
          pcd_header(["x", "y", "z"], [8] * 3, ["F"] * 3, [1] * 3, 6, 1, "binary").encode() + raw[:50])
    # binary_compressed: fields one after the other, then LZF.
    n = len(pts)
    cols = b"".join(struct.pack(f"<{n}f", *[p[k] for p in pts]) for k in range(3))
    cols += struct.pack(f"<{n}I", *range(n))  # an extra field "label"
    for name, comp in (("compressed_literals.pcd", lzf_literals(cols)),):
        hdr = pcd_header(["x", "y", "z", "label"], [4] * 4, ["F", "F", "F", "U"], [1] * 4, 3, 2,
                         "binary_compressed").encode()
        write(t, name, hdr + struct.pack("<II", len(comp), len(cols)) + comp)
    same = struct.pack("<ff", 1.5, 2.5) * 6  # 48 bytes: x (6 floats), y ... repeating
    cols = same + same[:24] + same[:24]
    cols = (struct.pack("<6f", *[1.0] * 6) + struct.pack("<6f", *[2.0] * 6) +
            struct.pack("<6f", *[3.0] * 6))
    comp = lzf_with_backref(cols[:8] * (len(cols) // 8))
    hdr = pcd_header(["x", "y", "z"], [4] * 3, ["F"] * 3, [1] * 3, 6, 1, "binary_compressed").encode()
    write(t, "compressed_backref.pcd", hdr + struct.pack("<II", len(comp), len(cols)) + comp)
    write(t, "multicount.pcd",
          pcd_header(["x", "y", "z", "fpfh"], [4, 4, 4, 4], ["F", "F", "F", "F"], [1, 1, 1, 3], 2, 1, "ascii")
          + "1 2 3 0 0 0\n4 5 6 1 1 1\n")


# --------------------------------------------------------------------- PLY
def seeds_ply():
    t = "ply_reader_fuzzer"
    pts = grid(3, 2, 0.001, 0.0002, 2)
    hdr = ("ply\nformat ascii 1.0\ncomment fuzz seed\nelement vertex 6\nproperty float x\n"
           "property float y\nproperty float z\nproperty uchar red\nelement face 1\n"
           "property list uchar int vertex_indices\nend_header\n")
    write(t, "ascii.ply", hdr + "".join(f"{x:.6g} {y:.6g} {z:.6g} 255\n" for x, y, z in pts) + "3 0 1 2\n")
    for fmt, endian in (("binary_little_endian", "<"), ("binary_big_endian", ">")):
        hdr = (f"ply\nformat {fmt} 1.0\nobj_info seed\nelement camera 1\nproperty list uchar short c\n"
               "element vertex 6\nproperty double x\nproperty int16 i\nproperty double y\n"
               "property double z\nend_header\n").encode()
        body = struct.pack(endian + "B2h", 2, 7, 8)
        body += b"".join(struct.pack(endian + "dhdd", x, 3, y, z) for x, y, z in pts)
        write(t, f"{fmt}.ply", hdr + body)
        write(t, f"{fmt}_truncated.ply", hdr + body[:40])
    hdr = ("ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty uchar x\n"
           "property char y\nproperty ushort z\nproperty uint32 w\nend_header\n").encode()
    write(t, "int_types.ply", hdr + b"".join(struct.pack("<BbHI", i, -i, 300 * i, i) for i in range(4)))
    write(t, "no_vertex.ply", "ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int v\nend_header\n")
    write(t, "bad_line.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
          "property float z\nend_header\n1 2 3\n4 5\n")


# --------------------------------------------------------------------- XYZ
def seeds_xyz():
    t = "xyz_reader_fuzzer"
    pts = grid(4, 3, 0.5, 0.1, 3)
    write(t, "spaces.xyz", "".join(f"{x:.6g} {y:.6g} {z:.6g}\n" for x, y, z in pts))
    write(t, "tyscan_header.xyz", "Exported selected points by TYScan 2012\n12\n"
          + "".join(f"{x:.6g}\t{y:.6g}\t{z:.6g}\t200\r\n" for x, y, z in pts))
    write(t, "csv_header.csv", "x,y,z,intensity\n" + "".join(f"{x:.6g}, {y:.6g} ,{z:.6g},1\n" for x, y, z in pts))
    write(t, "semicolon_quoted.csv", "# comment\n// another\n\"1.5\";\"2.5\";\"3.5\"\n4;5;6;x\n")
    write(t, "decimal_comma.csv", "1,5;2,5;3,5\n")
    write(t, "garbage_after_data.xyz", "1 2 3\n4 5 6\nnot a point\n")
    write(t, "nan_inf.xyz", "1 2 3\nnan 1 2\n1 inf 2\n-inf 1e308 1e-320\n")
    write(t, "two_values.xyz", "1 2 3\n4 5\n")


# ------------------------------------------------------------------ Modbus
def seeds_modbus():
    t = "modbus_reply_fuzzer"
    ok = [1200, 0, 10000, 5000, 0, 1750, 875, 1, 0x0100]
    write(t, "all_valid.bin", bytes([1]) + struct.pack("<9H", *ok))
    write(t, "invalid_markers.bin", bytes([1]) + struct.pack("<9H", 0xFFFF, 10001, 0, 0, 1751, 0, 0, 0, 0x0200))
    write(t, "status_bits.bin", bytes([1]) + struct.pack("<9H", 0, 0, 0, 0, 0, 0, 0, 0, 0x010F))
    write(t, "short_reply.bin", bytes([0]) + struct.pack("<3H", 10, 20, 30))
    write(t, "long_reply_setpoint.bin", bytes([2]) + struct.pack("<9H", *ok) + bytes([50]))
    write(t, "setpoint_over.bin", bytes([0xFF, 200]))


# --------------------------------------------------------------- Requests
def load_proto():
    out = tempfile.mkdtemp(prefix="clawplan-seeds-")
    subprocess.run(["/usr/bin/protoc", "-I", os.path.join(ROOT, "proto"), "--python_out", out,
                    "grasp/v1/grasp.proto"], check=True)
    sys.path.insert(0, out)
    from grasp.v1 import grasp_pb2  # noqa: E402
    return grasp_pb2


def wall_request(pb, nx, ny, spacing, rms, seed, use_float=False):
    req = pb.AnalyzeRequest()
    flat = [c for p in grid(nx, ny, spacing, rms, seed) for c in p]
    if use_float:
        req.cloud.xyz.extend(flat)
    else:
        req.cloud.xyz_f64.extend(flat)
    req.cloud.width, req.cloud.height = nx, ny
    req.discriminator.hook_radius_m = 1.5 * spacing
    req.discriminator.theta_min_deg = 30
    return req


def small_claw(pb, claw, spacing):
    claw.hook_tip_radius_m = 1.5 * spacing
    claw.stroke_m = 6 * spacing
    claw.theta_min_deg = 30
    for name, (u, v) in (("upper", (0, 3)), ("lower", (0, -3)), ("left", (-3, 0)), ("right", (3, 0))):
        arm = getattr(claw, name)
        arm.offset_m.u, arm.offset_m.v = u * spacing, v * spacing
        arm.hook_count = 2
        arm.hook_spacing_m = spacing


def seeds_requests():
    pb = load_proto()
    a, p = "analyze_request_fuzzer", "plan_grasp_request_fuzzer"
    s = 1e-3
    req = wall_request(pb, 10, 10, s, 0.4 * s, 4)
    write(a, "plain_grid.pb", req.SerializeToString())
    req.discriminator.drag_directions.add(x=0, y=-1, z=0)
    req.discriminator.drag_directions.add(x=1, y=0, z=0)
    req.discriminator.include_boundary = True
    req.detail.point_coordinates = True
    req.detail.triangles = True
    req.detail.triangle_details = True
    req.detail.analysed_cloud = True
    write(a, "details_directions.pb", req.SerializeToString())
    req = wall_request(pb, 8, 8, s, 0.4 * s, 5, use_float=True)
    req.wall_frame.estimate = True
    req.wall_frame.up.y = 1
    req.crop.x_min_m, req.crop.x_max_m, req.crop.y_min_m, req.crop.y_max_m = 0.001, 0.006, 0.001, 0.006
    req.roughness.gaussian_cutoff_m = 0.004
    write(a, "float_frame_crop.pb", req.SerializeToString())
    req = wall_request(pb, 9, 7, s, 0.3 * s, 6)
    req.cloud.width = req.cloud.height = 0
    req.resample.spacing_m = 1.2e-3
    req.resample.method = pb.RESAMPLE_METHOD_SCATTERED
    write(a, "resample_scattered.pb", req.SerializeToString())
    req.resample.method = pb.RESAMPLE_METHOD_BICUBIC
    req.cloud.width, req.cloud.height = 9, 7
    write(a, "resample_bicubic.pb", req.SerializeToString())
    req = wall_request(pb, 12, 12, s, 0.4 * s, 7)
    req.plan.top_k = 3
    req.plan.yaw_min_deg, req.plan.yaw_max_deg, req.plan.yaw_step_deg = -10, 10, 10
    small_claw(pb, req.claw, s)
    write(a, "plan_option.pb", req.SerializeToString())
    bad = wall_request(pb, 3, 3, s, 0.4 * s, 8)
    del bad.cloud.xyz_f64[-1]
    write(a, "bad_length.pb", bad.SerializeToString())
    bad = wall_request(pb, 3, 3, s, 0.4 * s, 8)
    bad.discriminator.theta_min_deg = 95
    write(a, "bad_theta.pb", bad.SerializeToString())

    preq = pb.PlanGraspRequest()
    preq.analysis.CopyFrom(wall_request(pb, 14, 14, s, 0.4 * s, 9))
    small_claw(pb, preq.claw, s)
    preq.search.top_k = 2
    preq.search.min_separation_m = 2 * s
    write(p, "reused_contacts.pb", preq.SerializeToString())
    preq.claw.hook_tip_radius_m = 1.2 * s
    preq.search.yaw_min_deg, preq.search.yaw_max_deg, preq.search.yaw_step_deg = -20, 20, 10
    preq.search.position_step_m = 0.8 * s
    preq.search.return_infeasible = True
    preq.search.allow_partial_coverage = True
    preq.search.coverage_cell_m = 2 * s
    preq.search.lateral_tolerance_m = s
    write(p, "fresh_contacts_yaw.pb", preq.SerializeToString())
    preq = pb.PlanGraspRequest()
    preq.analysis.CopyFrom(wall_request(pb, 10, 10, s, 0.4 * s, 10))
    preq.analysis.resample.spacing_m = s
    small_claw(pb, preq.claw, s)
    preq.search.centre_range.x_min_m, preq.search.centre_range.x_max_m = 0.002, 0.007
    preq.search.centre_range.y_min_m, preq.search.centre_range.y_max_m = 0.002, 0.007
    preq.search.min_longitudinal_hooks = 1
    preq.search.safety_factor = 1.5
    write(p, "resample_centre_range.pb", preq.SerializeToString())
    bad = pb.PlanGraspRequest()
    bad.analysis.CopyFrom(wall_request(pb, 4, 4, s, 0.4 * s, 11))
    bad.analysis.plan.top_k = 1
    write(p, "plan_inside_analysis.pb", bad.SerializeToString())
    bad.analysis.ClearField("plan")
    bad.claw.upper.hook_count = 0
    write(p, "bad_hook_count.pb", bad.SerializeToString())


if __name__ == "__main__":
    seeds_pcd()
    seeds_ply()
    seeds_xyz()
    seeds_modbus()
    seeds_requests()
    for t in sorted(os.listdir(CORPUS)):
        files = os.listdir(os.path.join(CORPUS, t))
        print(f"{t}: {len(files)} seeds")
