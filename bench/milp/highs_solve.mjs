// Runs HiGHS (npm package `highs`, WebAssembly, one thread) on one MPS file and
// prints one JSON line {solver, status, objective, bound, nodes, time_s}.
// Usage: node highs_solve.mjs FILE.mps TIME_LIMIT_S
// The package is installed by bench/milp/run_peers.sh (npm install highs into
// bench/milp/node_modules); it is a benchmark peer only, never linked into duet.
import { existsSync, readFileSync } from "node:fs";
import loadHighs from "highs";

const [file, limit] = process.argv.slice(2);
const highs = await loadHighs();
// V8 compiles WebAssembly functions lazily on first call, which added 1-1.5 s to
// the first solve of a process (p0033: 1.7 s cold, 0.4 s warm, 2026-12-15). Solving
// MIPLIB's p0033 first, untimed, compiles the MIP code paths (presolve, cuts,
// branching) so that HiGHS's figure is the solve alone. A tiny LP-format model did
// not help: presolve solved it without reaching that code.
{
  const warmFile = new URL("../../../shared/data/miplib/p0033.mps", import.meta.url);
  if (existsSync(warmFile)) {
    const warm = highs.createModel({ format: "mps", data: readFileSync(warmFile, "utf8") });
    try {
      warm.options.set({ output_flag: false });
      warm.run();
    } finally {
      warm.dispose();
    }
  }
}
const data = readFileSync(file, "utf8");
const model = highs.createModel({ format: "mps", data });
try {
  model.options.set({ output_flag: false, time_limit: Number(limit), mip_rel_gap: 1e-6 });  // the Wasm build is single-threaded
  const t0 = process.hrtime.bigint();
  model.run();
  const time_s = Number(process.hrtime.bigint() - t0) / 1e9;
  const code = model.getModelStatus();
  const names = Object.fromEntries(Object.entries(highs.constants.modelStatus).map(([k, v]) => [v, k]));
  const status = names[code] ?? String(code);
  const get = (k) => {
    try {
      const v = model.info.get(k);
      return typeof v === "bigint" ? Number(v) : v;
    } catch {
      return null;
    }
  };
  console.log(JSON.stringify({
    solver: "highs",
    status,
    objective: get("objective_function_value"),
    bound: get("mip_dual_bound"),
    nodes: get("mip_node_count"),
    time_s,
  }));
} finally {
  model.dispose();
}
