// Runs HiGHS (npm package `highs`, WebAssembly, single thread) on one MPS file
// and prints one JSON object: {status, objective, iterations, time_s, version}.
// time_s covers reading the MPS bytes into HiGHS and the solve, not the start
// of node, the loading of the WebAssembly module or a warm-up solve of a tiny LP.
// Usage: node highs_solve.js FILE.mps TIME_LIMIT_S   (HIGHS_JS: path of the package)
"use strict";
const fs = require("fs");
const loadHighs = require(process.env.HIGHS_JS || "highs");

const kStatus = {7: "optimal", 8: "infeasible", 9: "unbounded_or_infeasible", 10: "unbounded",
                 13: "time_limit", 14: "iteration_limit"};

(async () => {
  const [file, limit] = process.argv.slice(2);
  const highs = await loadHighs();
  // Warm-up on a tiny LP so that the one-off WebAssembly compilation is not timed.
  highs.withModel({format: "lp", data: "Minimize\n obj: x\nSubject To\n c: x >= 1\nEnd\n"}, (m) => {
    m.options.set({output_flag: false});
    m.run();
  });
  const data = new Uint8Array(fs.readFileSync(file));
  const t0 = process.hrtime.bigint();
  const model = highs.createModel({format: "mps", data});
  try {
    model.options.set({output_flag: false, time_limit: Number(limit), solver: "simplex"});
    model.run();
    const t1 = process.hrtime.bigint();
    const code = model.getModelStatus();
    const out = {
      status: kStatus[code] || `status_${code}`,
      objective: code === 7 ? model.getObjectiveValue() : null,
      iterations: Number(model.info.get("simplex_iteration_count")),
      time_s: Number(t1 - t0) / 1e9,
      version: require((process.env.HIGHS_JS || "highs") + "/package.json").version,
    };
    console.log(JSON.stringify(out));
  } finally {
    model.dispose();
  }
})().catch((e) => {
  console.log(JSON.stringify({status: "error", error: String(e)}));
  process.exit(2);
});
