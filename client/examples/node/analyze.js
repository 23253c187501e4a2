// A grpc-js client of grasp_server, from proto/ unchanged (README.md here).
//
//   node analyze.js [HOST:PORT]      (default: CLAWPLAN_SERVER, else 127.0.0.1:50051)
//
// Analyzes a small synthetic wall (a sine groove a hook can catch), prints
// the graspable points per drag direction, then sends two requests the
// server refuses and prints the google.rpc details of each: a field
// violation for a bad field and for a cloud over max_points (which must not
// be retried), or RetryInfo when the server is busy. Exits 0 when every
// answer is as expected, 1 otherwise.
"use strict";

const path = require("path");
const grpc = require("@grpc/grpc-js");
const protoLoader = require("@grpc/proto-loader");

const PROTO_DIR = path.resolve(__dirname, "../../../proto");
const load = (file) =>
  grpc.loadPackageDefinition(
    protoLoader.loadSync(path.join(PROTO_DIR, file), {
      includeDirs: [PROTO_DIR],
      keepCase: true,
      longs: Number,
      enums: String,
      defaults: true,
    }));
const grasp = load("grasp/v1/grasp.proto").grasp.v1;
// google.rpc.Status / BadRequest / RetryInfo decode with protobufjs, which
// proto-loader brings along.
const protobuf = require("protobufjs");
const rpc = new protobuf.Root();
rpc.resolvePath = (_origin, target) =>
  target.startsWith("google/protobuf/") ? target : path.join(PROTO_DIR, target);
rpc.loadSync(["google/rpc/status.proto", "google/rpc/error_details.proto"], { keepCase: true });
rpc.resolveAll();
const RpcStatus = rpc.lookupType("google.rpc.Status");
const detailTypes = {
  "type.googleapis.com/google.rpc.BadRequest": rpc.lookupType("google.rpc.BadRequest"),
  "type.googleapis.com/google.rpc.RetryInfo": rpc.lookupType("google.rpc.RetryInfo"),
};

// An organized nx x ny grid at `spacing` metres with a groove along y.
function wavyGrid(nx, ny, spacing = 4e-6) {
  const xyz_f64 = [];
  for (let j = 0; j < ny; ++j) {
    for (let i = 0; i < nx; ++i) {
      const x = (i - (nx - 1) / 2) * spacing, y = (j - (ny - 1) / 2) * spacing;
      xyz_f64.push(x, y, 30e-6 * Math.sin((2 * Math.PI * y) / 80e-6) +
                           5e-6 * Math.sin((2 * Math.PI * x) / 60e-6));
    }
  }
  return { width: nx, height: ny, xyz_f64 };
}

// The google.rpc.Status details of a failed call, as plain objects.
function details(error) {
  const bin = error.metadata && error.metadata.get("grpc-status-details-bin")[0];
  if (!bin) return [];
  const status = RpcStatus.decode(bin);
  return status.details.map((any) => {
    const type = detailTypes[any.type_url || any.typeUrl];
    return type ? { type: type.name, ...type.toObject(type.decode(any.value), { longs: Number }) }
                : { type: any.type_url || any.typeUrl };
  });
}

const call = (client, method, request) =>
  new Promise((resolve) => {
    const deadline = new Date(Date.now() + 30000);
    client[method](request, { deadline }, (error, response) => resolve({ error, response }));
  });

async function main() {
  const address = process.argv[2] || process.env.CLAWPLAN_SERVER || "127.0.0.1:50051";
  const client = new grasp.GraspPlanner(address, grpc.credentials.createInsecure());
  let ok = true;
  const expect = (cond, what) => {
    if (!cond) {
      console.error("unexpected: " + what);
      ok = false;
    }
  };

  const info = await call(client, "GetServerInfo", {});
  if (info.error) throw new Error("GetServerInfo: " + info.error.message);
  console.log(`server ${address}: version ${info.response.version}, ` +
              `max_points ${info.response.max_points}`);

  const request = {
    cloud: wavyGrid(40, 40),
    discriminator: {
      hook_radius_m: 10e-6,
      theta_min_deg: 30,
      drag_directions: [{ x: 0, y: -1, z: 0 }, { x: 0, y: 1, z: 0 }],
    },
  };
  const good = await call(client, "Analyze", request);
  expect(!good.error, "Analyze failed: " + (good.error && good.error.message));
  if (!good.error) {
    const r = good.response;
    console.log(`analysed ${r.points_analysed} points, ${r.contactable_triangle_count} ` +
                "contactable triangles");
    for (const d of r.directions) {
      console.log(`  drag (${d.direction.x}, ${d.direction.y}, ${d.direction.z}): ` +
                  `${d.graspable_point_count} graspable points`);
    }
    expect(r.points_analysed === 1600, "points_analysed " + r.points_analysed);
  }

  // A bad field: INVALID_ARGUMENT with a field violation naming it.
  const bad = await call(client, "Analyze",
                         { ...request, discriminator: { hook_radius_m: -1 } });
  expect(bad.error && bad.error.code === grpc.status.INVALID_ARGUMENT, "bad radius accepted");
  if (bad.error) {
    const d = details(bad.error);
    console.log(`bad radius: ${grpc.status[bad.error.code]}: ${bad.error.details}`);
    console.log("  details: " + JSON.stringify(d));
    expect(d.length === 1 && d[0].type === "BadRequest" &&
           d[0].field_violations[0].field === "discriminator.hook_radius_m",
           "no field violation for discriminator.hook_radius_m");
  }

  // A cloud beyond the server's max_points: FAILED_PRECONDITION, never
  // worth retrying unchanged.
  const limit = Number(info.response.max_points);
  const side = Math.ceil(Math.sqrt(limit + 1));
  if (side <= 2000) {
    const big = await call(client, "Analyze", { cloud: wavyGrid(side, side) });
    expect(big.error && big.error.code === grpc.status.FAILED_PRECONDITION,
           "oversized cloud not refused with FAILED_PRECONDITION");
    if (big.error) {
      const d = details(big.error);
      console.log(`${side * side} points: ${grpc.status[big.error.code]}: ${big.error.details}`);
      console.log("  details: " + JSON.stringify(d));
      expect(d.length === 1 && d[0].field_violations[0].field === "cloud",
             "no field violation for cloud");
    }
  } else {
    console.log(`(max_points ${limit}: too large to try the limit here)`);
  }
  client.close();
  process.exit(ok ? 0 : 1);
}

main().catch((e) => {
  console.error(e.message);
  process.exit(1);
});
