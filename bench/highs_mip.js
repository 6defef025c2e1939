// Runs HiGHS (npm package `highs`: WebAssembly, always single-threaded; it refuses a `threads` option) as a MILP solver on
// one MPS file; prints one JSON object {status, objective, bound, time_s, version}.
// time_s covers the MPS load and the solve (not node start-up or module loading).
// Usage: node highs_mip.js FILE.mps TIME_LIMIT_S   (HIGHS_JS: path of the package)
"use strict";
const fs = require("fs");
const pkg = process.env.HIGHS_JS || "highs";
const loadHighs = require(pkg);
const kStatus = {7: "optimal", 8: "infeasible", 13: "time_limit"};
(async () => {
  const [file, limit] = process.argv.slice(2);
  const highs = await loadHighs();
  const data = new Uint8Array(fs.readFileSync(file));
  const t0 = process.hrtime.bigint();
  const model = highs.createModel({format: "mps", data});
  try {
    model.options.set({output_flag: false, time_limit: Number(limit)});
    model.run();
    const t1 = process.hrtime.bigint();
    const code = model.getModelStatus();
    let objective = null;
    try { objective = model.getObjectiveValue(); } catch (e) { objective = null; }
    console.log(JSON.stringify({status: kStatus[code] || `status_${code}`, objective,
                                bound: Number(model.info.get("mip_dual_bound")),
                                time_s: Number(t1 - t0) / 1e9, version: require(pkg + "/package.json").version}));
  } finally {
    model.dispose();
  }
})().catch((e) => { console.log(JSON.stringify({status: "error", message: String(e)})); process.exit(1); });
