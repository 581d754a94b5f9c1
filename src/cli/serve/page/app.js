// The polygrasp explorer: the part, fingers dragged along its boundary, and the answers of the
// server's API (POST /api/VERB, the command line's JSON) drawn as they change.
"use strict";

const COLOURS = ["#d55e00", "#0072b2", "#009e73", "#e69f00", "#cc79a7"];
const SVGNS = "http://www.w3.org/2000/svg";
const $ = (id) => document.getElementById(id);

// What the page shows: the part, the fingers, and what the buttons found.
const state = {
  asset: null, // the shipped asset's name, when the part is one
  part: null, // {name, vertices, center?}
  mu: 0.5,
  contacts: [], // [{edge, s, model}]
  goal: null, // [{edge, s}]
  slides: [], // per finger: intervals
  check: null,
  samples: null,
  regions: null,
  plan: null,
  frame: null, // the plan step shown
};

// For tests and for the curious: the state, the update times (ms), and the world-to-screen map.
window.polygrasp = { state, timings: [], phases: [], updates: 0, toScreen, place, ready: false, idle };

/// Resolves when no round of answers is running or waiting.
function idle() {
  return new Promise((resolve) => {
    const look = () => (!running && !again ? resolve() : setTimeout(look, 1));
    look();
  });
}

// ---- the API -------------------------------------------------------------------------------

async function api(verb, query, body) {
  const q = new URLSearchParams(query || {}).toString();
  const r = await fetch(`/api/${verb}${q ? "?" + q : ""}`, {
    method: "POST",
    headers: { "content-type": "application/json" },
    body: JSON.stringify(body || scene()),
  });
  const text = await r.text();
  if (!r.ok) {
    let message = text;
    try { message = JSON.parse(text).error; } catch (e) { /* not JSON */ }
    throw new Error(message);
  }
  return verb === "draw" ? text : JSON.parse(text);
}

/// The scene of the view, as the command line reads it.
function scene() {
  const s = { name: state.part.name || "part", vertices: state.part.vertices, mu: state.mu };
  if (state.part.center) s.center = state.part.center;
  // A contact's own friction, where the scene gave one, else the slider's.
  s.contacts = state.contacts.map((c) =>
    c.mu == null ? { edge: c.edge, s: c.s, model: c.model } : { edge: c.edge, s: c.s, model: c.model, mu: c.mu });
  return s;
}

// ---- geometry --------------------------------------------------------------------------------

function vertices() { return state.part.vertices; }
function ends(e) { const v = vertices(); return [v[e], v[(e + 1) % v.length]]; }
function at(e, s) { const [a, b] = ends(e); return [a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])]; }
function turn() {
  const v = vertices();
  let area = 0;
  for (let i = 0; i < v.length; i++) {
    const a = v[i], b = v[(i + 1) % v.length];
    area += a[0] * b[1] - b[0] * a[1];
  }
  return area > 0 ? 1 : -1;
}
/// Edge e's inward unit normal.
function normal(e) {
  const [a, b] = ends(e);
  const dx = b[0] - a[0], dy = b[1] - a[1], l = Math.hypot(dx, dy);
  const t = turn();
  return [(-dy / l) * t, (dx / l) * t];
}
/// The boundary point nearest p: {edge, s}.
function nearest(p) {
  const v = vertices();
  let best = { edge: 0, s: 0.5, d: Infinity };
  for (let e = 0; e < v.length; e++) {
    const [a, b] = ends(e);
    const dx = b[0] - a[0], dy = b[1] - a[1];
    const l2 = dx * dx + dy * dy;
    let s = l2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2 : 0;
    s = Math.min(1, Math.max(0, s));
    const q = [a[0] + s * dx, a[1] + s * dy];
    const d = Math.hypot(p[0] - q[0], p[1] - q[1]);
    if (d < best.d) best = { edge: e, s, d };
  }
  // Inside the edge: the verbs take s in (0, 1).
  best.s = Math.min(1 - 1e-9, Math.max(1e-9, best.s));
  return best;
}
function bounds() {
  const v = vertices();
  let lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
  for (const p of v) { lo = [Math.min(lo[0], p[0]), Math.min(lo[1], p[1])]; hi = [Math.max(hi[0], p[0]), Math.max(hi[1], p[1])]; }
  return { lo, hi, diag: Math.hypot(hi[0] - lo[0], hi[1] - lo[1]), short: Math.min(hi[0] - lo[0], hi[1] - lo[1]) };
}

// ---- drawing ---------------------------------------------------------------------------------

const view = $("view");
let world = null; // the <g> in world coordinates (y up)

function el(name, attrs, parent) {
  const e = document.createElementNS(SVGNS, name);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  (parent || world).appendChild(e);
  return e;
}
/// A pixel, in world units.
function px() {
  const r = view.getBoundingClientRect();
  const vb = view.viewBox.baseVal;
  return Math.max(vb.width / r.width, vb.height / r.height);
}
function toScreen(x, y) {
  const m = world.getScreenCTM();
  return [m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f];
}
function toWorld(cx, cy) {
  const m = world.getScreenCTM().inverse();
  return [m.a * cx + m.c * cy + m.e, m.b * cx + m.d * cy + m.f];
}

function frame() {
  const { lo, hi, diag } = bounds();
  const m = 0.12 * diag;
  view.setAttribute("viewBox", `${lo[0] - m} ${-(hi[1] + m)} ${hi[0] - lo[0] + 2 * m} ${hi[1] - lo[1] + 2 * m}`);
  view.setAttribute("preserveAspectRatio", "xMidYMid meet");
}

function draw() {
  view.textContent = "";
  world = el("g", { transform: "scale(1 -1)" }, view);
  const p = px();
  const { diag, short } = bounds();
  el("polygon", {
    points: vertices().map((q) => q.join(",")).join(" "),
    fill: "#f3f3f1", stroke: "#333", "stroke-width": 1.6, "vector-effect": "non-scaling-stroke",
    "stroke-linejoin": "miter", "data-testid": "part",
  });
  // Regions: each finger's certified segment.
  if (state.regions && state.regions.regions.length) {
    state.regions.regions[0].forEach((seg, i) => band(seg.edge, seg.s[0], seg.s[1], COLOURS[i], 9, 0.55, "region"));
  }
  // Slide intervals, each finger's just inside its edge, at its own depth when fingers share it.
  state.contacts.forEach((c, i) => {
    const depth = state.contacts.slice(0, i).filter((o) => o.edge === c.edge).length;
    for (const [lo, hi] of state.slides[i] || []) band(c.edge, lo, hi, COLOURS[i], 5, 0.9, "slide", 4 + 7 * depth);
  });
  // Sample cloud.
  if (state.samples) {
    const top = Math.max(1e-12, ...state.samples.samples.map((s) => s.epsilon));
    for (const sm of state.samples.samples) {
      for (const c of sm.contacts) {
        const q = at(c.edge, c.s);
        el("circle", { cx: q[0], cy: q[1], r: 2.2 * p, fill: viridis(sm.epsilon / top), "fill-opacity": 0.8, class: "sample" });
      }
    }
  }
  // The goal's places.
  for (const g of state.goal || []) {
    const q = at(g.edge, g.s);
    el("circle", { cx: q[0], cy: q[1], r: 7 * p, fill: "none", stroke: "#999", "stroke-width": 1.5, "vector-effect": "non-scaling-stroke" });
  }
  // Fingers: cone, normal, dot, number.
  const length = Math.min(0.1 * diag, 0.48 * short, 40 * p);
  state.contacts.forEach((c, i) => {
    const q = at(c.edge, c.s), n = normal(c.edge), t = [n[1], -n[0]];
    if (c.model === "frictional") {
      const a = Math.atan(c.mu == null ? state.mu : c.mu), l = 1.25 * length;
      const d1 = [n[0] * Math.cos(a) + t[0] * Math.sin(a), n[1] * Math.cos(a) + t[1] * Math.sin(a)];
      const d2 = [n[0] * Math.cos(a) - t[0] * Math.sin(a), n[1] * Math.cos(a) - t[1] * Math.sin(a)];
      el("polygon", { points: `${q[0]},${q[1]} ${q[0] + l * d1[0]},${q[1] + l * d1[1]} ${q[0] + l * d2[0]},${q[1] + l * d2[1]}`,
        fill: COLOURS[i], "fill-opacity": 0.18, stroke: COLOURS[i], "stroke-opacity": 0.6, "vector-effect": "non-scaling-stroke" });
    }
    el("line", { x1: q[0], y1: q[1], x2: q[0] + length * n[0], y2: q[1] + length * n[1], stroke: COLOURS[i], "stroke-width": 2, "vector-effect": "non-scaling-stroke" });
    const dot = el("circle", { cx: q[0], cy: q[1], r: 7 * p, fill: COLOURS[i], stroke: "#fff", "stroke-width": 1.5,
      "vector-effect": "non-scaling-stroke", class: "finger", "data-finger": i + 1, "data-testid": `finger-${i + 1}` });
    dot.addEventListener("pointerdown", (ev) => startDrag(ev, i));
    const o = [q[0] - 18 * p * n[0], q[1] - 18 * p * n[1]];
    const label = el("text", { x: o[0], y: -o[1], transform: "scale(1 -1)", "font-size": 14 * p, "text-anchor": "middle",
      "dominant-baseline": "middle", fill: COLOURS[i], "font-weight": "bold" });
    label.textContent = String(i + 1);
  });
  // A plan's frame: the moving finger's path.
  if (state.plan && state.frame != null && state.plan.moves[state.frame]) {
    const m = state.plan.moves[state.frame];
    const a = at(m.from.edge, m.from.s), b = at(m.to.edge, m.to.s);
    el("line", { x1: a[0], y1: a[1], x2: b[0], y2: b[1], stroke: COLOURS[m.finger - 1], "stroke-width": 2,
      "stroke-dasharray": "5 4", "vector-effect": "non-scaling-stroke" });
  }
}

/// A band along edge e from s lo to hi, `inset` pixels inside it.
function band(e, lo, hi, colour, width, opacity, cls, inset) {
  const p = px(), n = normal(e), d = (inset == null ? 5 : inset) * p;
  const a = at(e, lo), b = at(e, hi);
  el("line", { x1: a[0] + d * n[0], y1: a[1] + d * n[1], x2: b[0] + d * n[0], y2: b[1] + d * n[1],
    stroke: colour, "stroke-width": width, "stroke-opacity": opacity, "vector-effect": "non-scaling-stroke", class: cls });
}

function viridis(t) {
  const stops = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
  t = Math.min(1, Math.max(0, t)) * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(t)), f = t - i;
  const c = stops[i].map((x, k) => Math.round(x + f * (stops[i + 1][k] - x)));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

// ---- the answers -----------------------------------------------------------------------------

let running = false, again = false;

/// Asks for the answers of the current grasp, at most one round at a time (a round asked for
/// while one runs runs after it, with the state then).
function schedule() {
  if (running) { again = true; return; }
  running = true;
  const started = performance.now();
  update().finally(() => {
    const ms = performance.now() - started;
    window.polygrasp.timings.push(ms);
    window.polygrasp.updates += 1;
    $("timing").textContent = `${ms.toFixed(1)} ms`;
    running = false;
    if (again) { again = false; schedule(); }
  });
}

async function update() {
  saveSoon();
  // One round trip: check (critical mu, the explanation for three fingers), each finger's slide
  // intervals under its own model, and the forces for the wrench (POST /api/view).
  const wrench = [$("fx").value, $("fy").value, $("mz").value].map(Number);
  const forces = wrench.some((w) => w !== 0) && wrench.every(Number.isFinite);
  let got;
  const asked = performance.now();
  try {
    got = await api("view", forces ? { wrench: wrench.join(",") } : {});
    window.polygrasp.phases.push({ answer: performance.now() - asked });
  } catch (e) {
    got = { check: { error: e.message }, slides: [], forces: null };
  }
  const errors = [got.check, ...got.slides].filter((a) => a && a.error).map((a) => a.error);
  $("error").textContent = errors.length ? errors[0] : "";
  const check = got.check && !got.check.error ? got.check : null;
  state.check = check;
  state.slides = state.contacts.map((_, i) => (got.slides[i] && got.slides[i].intervals) || []);
  const verdict = $("verdict");
  verdict.textContent = check ? check.status.replace("-", " ") : "-";
  verdict.className = "verdict " + (check ? check.status : "");
  $("epsilon").textContent = check ? check.epsilon.toFixed(6) : "-";
  $("critical").textContent = check ? (check.critical_mu == null ? "none" : check.critical_mu.toFixed(6)) : "-";
  $("configuration").textContent = check ? check.configuration || "-" : "-";
  $("explain").textContent = check && check.explain ? explanation(check.explain) : "(for three fingers)";
  if (forces && got.forces) {
    $("forces").textContent = got.forces.error ? got.forces.error : forcesText(got.forces);
  } else {
    $("forces").textContent = "(give a wrench)";
  }
  const drawn = performance.now();
  fingersPanel();
  draw();
  const last = window.polygrasp.phases[window.polygrasp.phases.length - 1];
  if (last) last.draw = performance.now() - drawn;
}

function explanation(x) {
  const lines = [`${x.verdict} (${x.combination})`, ...(x.equations || [])];
  if (x.pivots) lines.push(`pivots: ${x.pivots}`);
  if (x.margin != null) lines.push(`margin: ${x.margin}`);
  for (const q of x.inequalities || []) lines.push(`${q.inequality}${q.value != null ? ": " + q.value : ""}`);
  return lines.join("\n");
}

function forcesText(f) {
  if (!f.found) return f.reason || "no forces apply it";
  const row = (name, xs) => `${name}: ${xs.map((x) => x.toFixed(4)).join(", ")}`;
  return [row("normal", f.normal_forces), row("tangential", f.tangential_forces), `k ${f.k.toFixed(4)} (least ${f.k_min.toFixed(4)})`].join("\n");
}

function fingersPanel() {
  const box = $("fingers");
  box.textContent = "";
  state.contacts.forEach((c, i) => {
    const b = document.createElement("button");
    b.style.borderColor = COLOURS[i];
    b.style.color = COLOURS[i];
    b.dataset.testid = `model-${i + 1}`;
    const own = c.mu != null && c.model === "frictional" ? ` (mu ${c.mu})` : "";
    b.textContent = `${i + 1}: ${c.model}${own}, e${c.edge} s ${c.s.toFixed(4)}`;
    b.title = "click: frictional / frictionless";
    b.onclick = () => { c.model = c.model === "frictional" ? "frictionless" : "frictional"; schedule(); };
    box.appendChild(b);
  });
}

// ---- dragging --------------------------------------------------------------------------------

/// Drags finger i: the window follows the pointer (each redraw replaces the finger's circle).
function startDrag(ev, i) {
  ev.preventDefault();
  const move = (e) => {
    const n = nearest(toWorld(e.clientX, e.clientY));
    place(i, n.edge, n.s);
  };
  const up = () => {
    window.removeEventListener("pointermove", move);
    window.removeEventListener("pointerup", up);
  };
  window.addEventListener("pointermove", move);
  window.addEventListener("pointerup", up);
}

/// Puts finger i (from 0) at (edge, s) and asks for the answers.
function place(i, edge, s) {
  state.contacts[i].edge = edge;
  state.contacts[i].s = s;
  draw();
  schedule();
}

// ---- the part and the URL --------------------------------------------------------------------

function load(scene, asset) {
  state.asset = asset || null;
  state.part = { name: scene.name || asset || "part", vertices: scene.vertices, center: scene.center };
  if (typeof scene.mu === "number") state.mu = scene.mu;
  const n = vertices().length;
  state.contacts = (scene.contacts || []).map((c) => ({
    edge: c.edge, s: c.s, model: c.model === "frictionless" ? "frictionless" : "frictional",
    mu: typeof c.mu === "number" ? c.mu : null,
  }));
  if (state.contacts.length < 2) {
    state.contacts = [0, 1, 2].map((k) => ({ edge: Math.floor((k * n) / 3) % n, s: 0.5, model: "frictional" }));
  }
  state.goal = null; state.samples = null; state.regions = null; state.plan = null; state.frame = null;
  $("mu").value = state.mu; $("mu-value").textContent = state.mu;
  $("count").value = state.contacts.length;
  mapChoices();
  frame();
  schedule();
}

/// The view in the URL (#v=...): the part (the asset's name, or its vertices), mu, the fingers.
function save() {
  const v = { mu: state.mu, contacts: state.contacts, goal: state.goal };
  if (state.asset) v.asset = state.asset; else v.part = state.part;
  history.replaceState(null, "", "#v=" + encodeURIComponent(JSON.stringify(v)));
}

/// The URL follows the view 0.3 s after it last changed: a dropped part's vertices make a long
/// URL, and writing it on every step of a drag slows the browser's requests (28 ms, not 6).
let saving = null;
function saveSoon() {
  clearTimeout(saving);
  saving = setTimeout(save, 300);
}

async function restore() {
  const m = location.hash.match(/^#v=(.*)$/);
  if (!m) return false;
  try {
    const v = JSON.parse(decodeURIComponent(m[1]));
    const part = v.asset ? await (await fetch(`/api/assets/${encodeURIComponent(v.asset)}`)).json() : v.part;
    load({ ...part, mu: v.mu, contacts: v.contacts }, v.asset);
    state.goal = v.goal || null;
    return true;
  } catch (e) {
    $("error").textContent = `the URL's view: ${e.message}`;
    return false;
  }
}

/// A file chosen or dropped: an object or scene (.json), or a part the server imports (an
/// image, an SVG drawing, GeoJSON, WKT: POST /api/import).
async function readFile(file) {
  const dot = file.name.lastIndexOf(".");
  const ext = dot < 0 ? "" : file.name.slice(dot + 1).toLowerCase();
  const stem = dot < 0 ? file.name : file.name.slice(0, dot);
  try {
    let part;
    const text = ext === "json" || ext === "" ? await file.text() : null;
    const parsed = text != null ? JSON.parse(text) : null;
    if (parsed && Array.isArray(parsed.vertices)) {
      part = parsed;
    } else {
      const q = new URLSearchParams({ format: ext || "json", name: stem });
      const r = await fetch(`/api/import?${q}`, { method: "POST", body: file });
      const answer = await r.json();
      if (!r.ok) throw new Error(answer.error);
      part = answer;
    }
    load({ ...part, name: part.name || stem }, null);
  } catch (e) {
    $("error").textContent = `${file.name}: ${e.message}`;
  }
}

// ---- the panels ------------------------------------------------------------------------------

function mapChoices() {
  for (const id of ["map-a", "map-b"]) {
    const s = $(id);
    s.textContent = "";
    state.contacts.forEach((_, i) => {
      const o = document.createElement("option");
      o.value = o.textContent = i + 1;
      s.appendChild(o);
    });
  }
  const k = state.contacts.length;
  $("map-a").value = k - 1;
  $("map-b").value = k;
}

async function showMap() {
  const a = $("map-a").value, b = $("map-b").value;
  const svg = $("map");
  try {
    const m = await api("map", { fingers: `${a},${b}`, resolution: 120 });
    svg.textContent = "";
    const n = m.rows.length, top = m.max_epsilon > 0 ? m.max_epsilon : 1;
    m.rows.forEach((row, r) => {
      for (const [lo, hi] of row.intervals) {
        el("rect", { x: lo, y: 1 - (r + 1) / n, width: hi - lo, height: 1 / n + 0.002, fill: "#2171b5" }, svg);
      }
    });
    const fa = state.contacts[a - 1], fb = state.contacts[b - 1];
    el("circle", { cx: fb.s, cy: 1 - fa.s, r: 0.025, fill: "none", stroke: "#d55e00", "stroke-width": 0.012, "data-testid": "map-grasp" }, svg);
    $("map-note").textContent = `s${b} across (exact), s${a} up: closure on ${(100 * m.fraction).toFixed(2)}% of the square; the ring is this grasp`;
  } catch (e) {
    $("map-note").textContent = e.message;
  }
}

async function find(verb) {
  const models = state.contacts.map((c) => (c.model === "frictional" ? "F" : "N")).join("");
  try {
    if (verb === "best") {
      const b = await api("best", { models }, { ...scene(), contacts: [] });
      if (!b.contacts) throw new Error("no grasp has closure");
      b.contacts.forEach((c, i) => { state.contacts[i].edge = c.edge; state.contacts[i].s = c.s; });
      $("found").textContent = `best: epsilon ${b.epsilon.toFixed(4)}, certified upper bound ${b.upper_bound.toFixed(4)}`;
    } else if (verb === "sample") {
      state.samples = await api("sample", { n: 400, models, seed: 1 }, { ...scene(), contacts: [] });
      $("found").textContent = `${state.samples.samples.length} placements, coloured by epsilon`;
    } else {
      state.regions = await api("regions", { models, top: 1 }, { ...scene() });
      const r = state.regions.regions.length;
      $("found").textContent = r ? `region 1 of ${state.regions.found}: every choice inside holds` : "no region";
    }
  } catch (e) {
    $("found").textContent = e.message;
  }
  schedule();
}

async function plan() {
  if (!state.goal) { $("steps").textContent = "set a goal first"; return; }
  try {
    const to = state.goal.map((g) => `${g.edge}:${g.s}`).join(",");
    state.plan = await api("plan", { to, "max-moves": 12 });
    const list = $("steps");
    list.textContent = "";
    if (!state.plan.found) { list.textContent = "no plan"; return; }
    state.plan.moves.forEach((m) => {
      const li = document.createElement("li");
      li.textContent = `${m.kind} finger ${m.finger}: e${m.from.edge} s ${m.from.s.toFixed(3)} to e${m.to.edge} s ${m.to.s.toFixed(3)}`;
      list.appendChild(li);
    });
  } catch (e) {
    $("steps").textContent = e.message;
  }
}

/// Plays the plan: each move in turn, a second each, the fingers where the move leaves them.
async function play() {
  if (!state.plan || !state.plan.found) return;
  const start = state.plan.start;
  start.forEach((p, i) => { state.contacts[i].edge = p.edge; state.contacts[i].s = p.s; });
  const items = [...$("steps").children];
  for (let k = 0; k < state.plan.moves.length; k++) {
    const m = state.plan.moves[k];
    state.frame = k;
    items.forEach((li, j) => li.classList.toggle("current", j === k));
    const steps = m.kind === "slide" ? 20 : 1;
    for (let j = 1; j <= steps; j++) {
      const s = m.kind === "slide" ? m.from.s + (j / steps) * (m.to.s - m.from.s) : m.to.s;
      if (m.kind !== "lift") { state.contacts[m.finger - 1].edge = m.to.edge; state.contacts[m.finger - 1].s = s; }
      draw();
      await new Promise((r) => setTimeout(r, m.kind === "slide" ? 40 : 600));
    }
  }
  state.frame = null;
  schedule();
}

function download(name, type, data) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(new Blob([data], { type }));
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

function python() {
  const sc = scene();
  return [
    "import polygrasp",
    "",
    `scene = ${JSON.stringify(sc)}`,
    'result = polygrasp.check(scene, critical_mu=True)',
    'print(result["status"], result["epsilon"], result["critical_mu"])',
    ...state.contacts.map((_, i) => `print(polygrasp.slide(scene, ${i + 1}, model="${state.contacts[i].model}")["intervals"])`),
  ].join("\n");
}

// ---- wiring ----------------------------------------------------------------------------------

async function start() {
  const names = await (await fetch("/api/assets")).json();
  const pick = $("asset");
  const own = document.createElement("option");
  own.value = ""; own.textContent = "(the server's)";
  pick.appendChild(own);
  for (const n of names) { const o = document.createElement("option"); o.value = o.textContent = n; pick.appendChild(o); }
  pick.onchange = async () => {
    if (!pick.value) { load(await (await fetch("/api/scene")).json(), null); return; }
    load(await (await fetch(`/api/assets/${encodeURIComponent(pick.value)}`)).json(), pick.value);
  };
  $("file").onchange = (e) => e.target.files[0] && readFile(e.target.files[0]);
  document.addEventListener("dragover", (e) => e.preventDefault());
  document.addEventListener("drop", (e) => { e.preventDefault(); if (e.dataTransfer.files[0]) readFile(e.dataTransfer.files[0]); });
  $("mu").oninput = () => { state.mu = Number($("mu").value); $("mu-value").textContent = state.mu; schedule(); };
  $("count").onchange = () => {
    const k = Math.min(5, Math.max(2, Number($("count").value) || 3));
    const n = vertices().length;
    while (state.contacts.length < k) state.contacts.push({ edge: (state.contacts.length * 2) % n, s: 0.5, model: "frictional" });
    state.contacts.length = k;
    mapChoices();
    schedule();
  };
  for (const id of ["fx", "fy", "mz"]) $(id).onchange = schedule;
  $("map-go").onclick = showMap;
  $("best").onclick = () => find("best");
  $("sample").onclick = () => find("sample");
  $("regions").onclick = () => find("regions");
  $("clear").onclick = () => { state.samples = null; state.regions = null; $("found").textContent = ""; draw(); };
  $("goal").onclick = () => { state.goal = state.contacts.map((c) => ({ edge: c.edge, s: c.s })); draw(); save(); };
  $("plan").onclick = plan;
  $("play").onclick = play;
  $("svg").onclick = async () => download("grasp.svg", "image/svg+xml", await api("draw"));
  $("png").onclick = async () => {
    const r = await fetch("/api/draw?format=png", { method: "POST", headers: { "content-type": "application/json" }, body: JSON.stringify(scene()) });
    download("grasp.png", "image/png", await r.blob());
  };
  $("json").onclick = () => download("scene.json", "application/json", JSON.stringify(scene(), null, 2) + "\n");
  $("python").onclick = () => { $("snippet").textContent = python(); };
  window.addEventListener("resize", draw);
  if (!(await restore())) load(await (await fetch("/api/scene")).json(), null);
  window.polygrasp.ready = true;
}

start();
