// The page of `foon serve`: it asks the server's JSON API (docs/serve.md)
// and draws what it answers; it holds no retrieval logic of its own. The
// whole state is in the address's fragment, so a view can be shared.
"use strict";

const $ = (id) => document.getElementById(id);

// What the view shows; written to and read from location.hash.
const state = {
  view: "tree",
  goal: "",          // a label
  goalObject: null,  // or a whole object, when one was picked
  algorithm: "optimal",
  paper: false,
  off: new Set(),    // ids of the loaded kitchen's objects left out
  add: [],           // objects added to the kitchen
  around: "",
  radius: 1,
};

let info = null;     // /api/info
let kitchen = [];    // /api/kitchen: the loaded kitchen
let additions = [];  // what the last why-not asked for

// ---- the address ---------------------------------------------------------

function writeHash() {
  const h = new URLSearchParams();
  h.set("view", state.view);
  if (state.goalObject) h.set("goal_json", JSON.stringify(state.goalObject));
  else if (state.goal) h.set("goal", state.goal);
  h.set("algorithm", state.algorithm);
  if (state.paper) h.set("paper", "1");
  if (state.off.size) h.set("off", [...state.off].sort((a, b) => a - b).join(","));
  if (state.add.length) h.set("add", JSON.stringify(state.add));
  if (state.around) h.set("around", state.around);
  if (state.radius !== 1) h.set("radius", String(state.radius));
  const text = "#" + h.toString();
  if (location.hash !== text) history.replaceState(null, "", text);
}

function readHash() {
  const h = new URLSearchParams(location.hash.slice(1));
  state.view = ["tree", "browse", "experiment"].includes(h.get("view")) ? h.get("view") : "tree";
  state.goalObject = null;
  state.goal = h.get("goal") || "";
  try {
    if (h.get("goal_json")) {
      state.goalObject = JSON.parse(h.get("goal_json"));
      state.goal = state.goalObject.label || "";
    }
  } catch (e) { state.goalObject = null; }
  state.algorithm = h.get("algorithm") || "optimal";
  state.paper = h.get("paper") === "1";
  state.off = new Set((h.get("off") || "").split(",").filter((x) => x !== "").map(Number));
  try { state.add = JSON.parse(h.get("add") || "[]"); } catch (e) { state.add = []; }
  if (!Array.isArray(state.add)) state.add = [];
  state.around = h.get("around") || "";
  state.radius = Math.max(1, Math.min(20, Number(h.get("radius") || 1) || 1));
}

// ---- talking to the server -----------------------------------------------

async function api(path, body) {
  const init = body === undefined ? {} : {
    method: "POST",
    headers: { "content-type": "application/json" },
    body: JSON.stringify(body),
  };
  const r = await fetch(path, init);
  const text = await r.text();
  if (!r.ok) {
    let message = text;
    try { message = JSON.parse(text).error; } catch (e) { /* not JSON */ }
    throw new Error(message || r.statusText);
  }
  return text;
}

const apiJson = async (path, body) => JSON.parse(await api(path, body));

function kitchenChanged() {
  return state.off.size > 0 || state.add.length > 0;
}

function kitchenObjects() {
  return kitchen.filter((o) => !state.off.has(o.id)).map((o) => o.object).concat(state.add);
}

// A retrieval of the chosen goal: GET while the kitchen is the loaded one,
// else a POST with the kitchen.
function retrieval(path, extra) {
  const goal = state.goalObject || state.goal;
  const algorithm = (extra && extra.algorithm) || state.algorithm;
  if (kitchenChanged()) {
    return api(`/api/${path}`, { goal, algorithm, paper: state.paper, kitchen: kitchenObjects() });
  }
  const q = new URLSearchParams();
  if (state.goalObject) q.set("goal_json", JSON.stringify(state.goalObject));
  else q.set("goal", state.goal);
  q.set("algorithm", algorithm);
  if (state.paper && path !== "why-not") q.set("paper", "1");
  return api(`/api/${path}?${q}`);
}

// ---- small pieces of DOM -------------------------------------------------

function el(tag, attrs, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === "class") e.className = v;
    else if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return e;
}

function describe(o) {
  const parts = [];
  if (o.states && o.states.length) parts.push(o.states.join(", "));
  if (o.ingredients && o.ingredients.length) parts.push(`contains {${o.ingredients.join(", ")}}`);
  if (o.container) parts.push(`in [${o.container}]`);
  return parts.length ? `${o.label} (${parts.join("; ")})` : o.label;
}

const sameObject = (a, b) => describe(a) === describe(b);

function probability(p) {
  return p === undefined || p === null ? "–" : p >= 0.001 ? p.toFixed(3) : p.toExponential(2);
}

// ---- pictures: pan, zoom, click ------------------------------------------

// A picture opens fitted to the width of its box and scrolls down, unless
// that makes its labels too small to read: then it opens at READABLE (its
// 10-pixel details at 8.5) and scrolls both ways. A small picture is not
// blown up past OPEN_MAX. "fit" shows it whole.
const READABLE = 0.85;
const OPEN_MAX = 1.25;
const MIN_SCALE = 0.05, MAX_SCALE = 4;

function showPicture(box, svgText, detailsBox) {
  box.innerHTML = svgText;
  const svg = box.querySelector("svg");
  if (!svg) return;
  const base = svg.getAttribute("viewBox").split(/\s+/).map(Number);
  svg.removeAttribute("width");
  svg.removeAttribute("height");
  box.base = base;
  const apply = () => {
    svg.style.width = `${base[2] * box.scale}px`;
    svg.style.height = `${base[3] * box.scale}px`;
  };
  // factor > 1 shows more (zooms out); the point at (fx, fy) of the box stays put.
  box.zoom = (factor, fx = 0.5, fy = 0.5) => {
    const px = box.scrollLeft + fx * box.clientWidth, py = box.scrollTop + fy * box.clientHeight;
    const old = box.scale;
    box.scale = Math.min(MAX_SCALE, Math.max(MIN_SCALE, old / factor));
    apply();
    const k = box.scale / old;
    box.scrollLeft = px * k - fx * box.clientWidth;
    box.scrollTop = py * k - fy * box.clientHeight;
  };
  box.fit = () => {
    box.scale = Math.min(box.clientWidth / base[2], box.clientHeight / base[3]);
    apply();
    box.scrollTo(0, 0);
  };
  const fitWidth = box.clientWidth / base[2];
  box.scale = box.clientWidth > 0 ? Math.min(OPEN_MAX, Math.max(READABLE, fitWidth)) : 1;
  apply();
  box.scrollTo(0, 0);
  box.view = true;
  box.detailsBox = detailsBox;
}

function setUpPicture(box) {
  let drag = null;
  box.addEventListener("wheel", (e) => {
    if (!box.view || !e.ctrlKey) return; // the wheel scrolls; Ctrl+wheel zooms
    e.preventDefault();
    const r = box.getBoundingClientRect();
    box.zoom(e.deltaY > 0 ? 1.15 : 1 / 1.15, (e.clientX - r.left) / r.width, (e.clientY - r.top) / r.height);
  }, { passive: false });
  box.addEventListener("pointerdown", (e) => {
    if (!box.view) return;
    drag = { x: e.clientX, y: e.clientY, left: box.scrollLeft, top: box.scrollTop, moved: false };
  });
  box.addEventListener("pointermove", (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    if (Math.abs(dx) + Math.abs(dy) > 4) drag.moved = true;
    if (!drag.moved) return;
    box.scrollLeft = drag.left - dx;
    box.scrollTop = drag.top - dy;
  });
  const end = () => { setTimeout(() => { drag = null; }, 0); };
  box.addEventListener("pointerup", end);
  box.addEventListener("pointerleave", end);
  box.addEventListener("click", (e) => {
    if (drag && drag.moved) return;
    const motion = e.target.closest("g.motion");
    const object = e.target.closest("g.object, g.again");
    if (motion) showUnit(Number(motion.dataset.unit), box.detailsBox);
    else if (object) showObject(Number(object.dataset.object), box.detailsBox);
  });
  const tools = box.parentElement.querySelector(".tools");
  tools.addEventListener("click", (e) => {
    const z = e.target.dataset.zoom;
    if (!z || !box.view) return;
    if (z === "fit") box.fit(); else box.zoom(z === "in" ? 1 / 1.3 : 1.3);
  });
}

// ---- details: a unit's FOON lines, the units around an object ------------

function unitLink(u, detailsBox) {
  return el("a", { href: "#", class: "unit-link", onclick: (e) => { e.preventDefault(); showUnit(u.unit, detailsBox); } },
    `unit ${u.unit}: ${u.motion}`);
}

async function showUnit(id, box) {
  box.hidden = false;
  box.replaceChildren(el("p", {}, "…"));
  try {
    const u = await apiJson(`/api/unit?id=${id}`);
    box.replaceChildren(
      el("h3", {}, `unit ${u.unit}: ${u.motion}`),
      el("p", { class: "at" }, "written at ", el("code", {}, u.at)),
      el("pre", { class: "foon-lines" }, u.text),
    );
  } catch (e) { box.replaceChildren(el("p", { class: "error" }, e.message)); }
}

async function showObject(id, box) {
  box.hidden = false;
  box.replaceChildren(el("p", {}, "…"));
  try {
    const o = await apiJson(`/api/object?id=${id}`);
    const list = (units) => units.length
      ? el("ul", {}, ...units.map((u) => el("li", {}, unitLink(u, box), " ", el("code", {}, u.at))))
      : el("p", { class: "muted" }, "none");
    box.replaceChildren(
      el("h3", {}, o.object.describe),
      el("p", {}, o.object.in_kitchen ? "in the kitchen" : "not in the kitchen"),
      el("h4", {}, "made by"), list(o.made_by),
      el("h4", {}, "used by"), list(o.used_by),
      el("button", { type: "button", onclick: () => browse(o.object.label) }, `browse around ${o.object.label}`),
    );
  } catch (e) { box.replaceChildren(el("p", { class: "error" }, e.message)); }
}

function browse(label) {
  state.around = label;
  state.radius = 1;
  state.view = "browse";
  update();
}

// ---- the tree --------------------------------------------------------------

let searchSeq = 0;

async function runSearch() {
  const seq = ++searchSeq;
  const summary = $("summary");
  const why = $("why-not");
  if (!state.goal && !state.goalObject) {
    summary.textContent = "Pick a goal.";
    return;
  }
  summary.textContent = `Searching for ${state.goal}…`;
  try {
    const [rowText, svg] = await Promise.all([retrieval("search"), retrieval("tree.svg")]);
    if (seq !== searchSeq) return;
    const row = JSON.parse(rowText);
    // A goal that cannot be made is drawn as the units that fail, the
    // blocking objects ringed; one that no unit makes is only words, which
    // the why-not box above shows with its links. The box is shown before
    // the picture goes in, so that it opens at the box's width.
    $("tree-picture").parentElement.hidden = Boolean(row.cannot_make) && !svg.includes('class="motion');
    showPicture($("tree-picture"), svg, $("details"));
    const mode = row.mode === "paper" ? "paper mode" : "sound";
    if (row.cannot_make) {
      summary.replaceChildren(el("strong", {}, row.goal), `: cannot be made from this kitchen (${row.algorithm}, ${mode}; ${row.time_ms} ms)`);
    } else {
      summary.replaceChildren(
        el("strong", {}, row.goal), `: ${row.algorithm}, ${mode} — `,
        el("span", { id: "units" }, `${row.units} ${row.units === 1 ? "unit" : "units"}`),
        `, probability ${probability(row.probability)}, ${row.time_ms} ms, `,
        row.executable ? "executable" : el("span", { class: "error" }, `not executable: ${row.why}`),
      );
    }
    showWhyNot(row);
    showSteps(row);
  } catch (e) {
    if (seq !== searchSeq) return;
    summary.replaceChildren(el("span", { class: "error" }, e.message));
    why.hidden = true;
    $("tree-picture").replaceChildren();
    $("steps").replaceChildren();
    setAdditions([]);
  }
}

// The schedule of the shown tree (its algorithm's) over the agents typed,
// as `foon schedule --format svg`; the server schedules with the loaded
// kitchen, so a changed one is said.
async function runSchedule() {
  const box = $("schedule-picture");
  const summary = $("schedule-summary");
  if (!state.goal && !state.goalObject) {
    summary.textContent = "Pick a goal.";
    return;
  }
  const q = new URLSearchParams();
  if (state.goalObject) q.set("goal_json", JSON.stringify(state.goalObject));
  else q.set("goal", state.goal);
  q.set("algorithm", state.algorithm);
  q.set("agents", $("schedule-agents").value.trim() || "robot,person");
  const note = kitchenChanged() ? " (with the loaded kitchen, not the changed one)" : "";
  summary.textContent = `Scheduling${note}…`;
  try {
    box.innerHTML = await api(`/api/schedule.svg?${q}`);
    summary.textContent = note ? `The schedule${note}:` : "";
  } catch (e) {
    box.replaceChildren();
    summary.replaceChildren(el("span", { class: "error" }, e.message));
  }
}

function showSteps(row) {
  const ol = $("steps");
  $("steps-heading").textContent = row.steps ? "Steps, in execution order"
    : "Units (the tree does not run, so there is no execution order)";
  $("steps-heading").hidden = !row.steps && !row.tree;
  if (row.steps) {
    ol.replaceChildren(...row.steps.map((s) => el("li", {},
      el("a", { href: "#", onclick: (e) => { e.preventDefault(); showUnit(s.unit, $("details")); } }, s.motion),
      `: ${s.inputs.join(" + ")} → ${s.outputs.join(" + ")}`)));
  } else if (row.tree) {
    ol.replaceChildren(...row.tree.map((u) => el("li", {},
      `${u.motion}: ${u.inputs.map(describe).join(" + ")} → ${u.outputs.map(describe).join(" + ")}`)));
  } else {
    ol.replaceChildren();
  }
}

function objectLink(o) {
  return el("a", { href: "#", class: "object-link", onclick: (e) => { e.preventDefault(); browse(o.label); } }, describe(o));
}

function showWhyNot(row) {
  const box = $("why-not");
  const c = row.cannot_make;
  if (!c) {
    box.hidden = true;
    setAdditions([]);
    return;
  }
  box.hidden = false;
  const blocking = el("p", {}, "Blocking: ");
  c.blocking.forEach((o, i) => { if (i) blocking.append(", "); blocking.append(objectLink(o)); });
  const parts = [el("h2", {}, "Why it cannot be made"), blocking];
  if (c.additions) {
    const p = el("p", { id: "additions" }, `Fewest additions (${c.additions.length}): `);
    c.additions.forEach((o, i) => { if (i) p.append(", "); p.append(objectLink(o)); });
    parts.push(p);
  }
  parts.push(el("ol", { class: "derivation" }, ...c.derivation.map((line) => el("li", {}, line))));
  const units = c.causes.flatMap((cause) => cause.units);
  if (units.length) {
    parts.push(el("p", { class: "muted" }, "The units that would make them: ",
      ...units.flatMap((u, i) => [i ? ", " : "", unitLink(u, $("details")), ` (${u.at})`])));
  }
  box.replaceChildren(...parts);
  setAdditions(c.additions || []);
}

function setAdditions(list) {
  additions = list;
  const b = $("add-asked");
  b.disabled = list.length === 0;
  b.textContent = list.length
    ? `add everything the why-not asks for (${list.length})`
    : "add everything the why-not asks for";
}

function addAsked() {
  for (const o of additions) {
    const loaded = kitchen.find((k) => sameObject(k.object, o));
    if (loaded) state.off.delete(loaded.id);
    else if (!state.add.some((a) => sameObject(a, o))) state.add.push(o);
  }
  update();
}

// ---- the kitchen -------------------------------------------------------------

function renderKitchen() {
  const box = $("kitchen");
  const filter = $("kitchen-filter").value.trim().toLowerCase();
  const groups = new Map();
  for (const o of kitchen) {
    if (!groups.has(o.label)) groups.set(o.label, []);
    groups.get(o.label).push({ key: `k${o.id}`, describe: o.describe, on: !state.off.has(o.id), id: o.id });
  }
  state.add.forEach((o, i) => {
    const label = o.label;
    if (!groups.has(label)) groups.set(label, []);
    groups.get(label).push({ key: `a${i}`, describe: `${describe(o)} (added)`, on: true, added: i });
  });
  const open = new Set([...box.querySelectorAll("details[open]")].map((d) => d.dataset.label));
  const labels = [...groups.keys()].sort();
  const out = [];
  for (const label of labels) {
    const items = groups.get(label).filter((i) => !filter || i.describe.toLowerCase().includes(filter));
    if (!items.length) continue;
    const all = groups.get(label);
    const onCount = all.filter((i) => i.on).length;
    const groupBox = el("input", { type: "checkbox", title: `all of ${label}` });
    groupBox.checked = onCount === all.length;
    groupBox.indeterminate = onCount > 0 && onCount < all.length;
    groupBox.addEventListener("click", (e) => e.stopPropagation());
    groupBox.addEventListener("change", () => {
      for (const i of all) toggle(i, groupBox.checked, false);
      update();
    });
    const d = el("details", { "data-label": label },
      el("summary", {}, groupBox, ` ${label} `, el("span", { class: "muted" }, `${onCount}/${all.length}`)),
      ...items.map((i) => {
        const c = el("input", { type: "checkbox", "data-kitchen": i.key });
        c.checked = i.on;
        c.addEventListener("change", () => { toggle(i, c.checked, true); });
        return el("label", { class: "item" }, c, ` ${i.describe}`);
      }));
    if (filter || open.has(label)) d.open = true;
    out.push(d);
  }
  box.replaceChildren(...out);
  const held = kitchen.length - state.off.size + state.add.length;
  $("kitchen-count").textContent = `${held} of ${kitchen.length} objects${state.add.length ? `, ${state.add.length} added` : ""}`;
}

function toggle(item, on, now) {
  if (item.added !== undefined) {
    if (!on) state.add = state.add.filter((_, j) => j !== item.added);
  } else if (on) state.off.delete(item.id);
  else state.off.add(item.id);
  if (now) update();
}

// ---- goal box with suggestions -------------------------------------------------

let suggestSeq = 0;
let suggestTimer = null;

function pickGoal(label, object) {
  state.goal = label;
  state.goalObject = object || null;
  $("goal").value = label;
  $("suggestions").hidden = true;
  if (state.view !== "tree") state.view = "tree";
  update();
}

async function suggest() {
  const text = $("goal").value.trim();
  const list = $("suggestions");
  const seq = ++suggestSeq;
  if (!text) { list.hidden = true; return; }
  try {
    const found = await apiJson(`/api/objects?q=${encodeURIComponent(text)}&limit=12`);
    if (seq !== suggestSeq) return;
    const items = [
      ...found.labels.map((l) => el("li", { class: "label", "data-label": l, onmousedown: (e) => { e.preventDefault(); pickGoal(l); } }, l)),
      ...found.objects.map((o) => el("li", { class: "object", "data-object": o.id, onmousedown: (e) => { e.preventDefault(); pickGoal(o.label, o.object); } }, o.describe)),
    ];
    list.replaceChildren(...items);
    list.hidden = items.length === 0;
  } catch (e) {
    list.replaceChildren(el("li", { class: "error" }, e.message));
    list.hidden = false;
  }
}

function goalKeys(e) {
  const list = $("suggestions");
  const items = [...list.querySelectorAll("li")];
  const at = items.findIndex((li) => li.classList.contains("active"));
  if (e.key === "ArrowDown" || e.key === "ArrowUp") {
    e.preventDefault();
    const next = e.key === "ArrowDown" ? Math.min(items.length - 1, at + 1) : Math.max(0, at - 1);
    items.forEach((li, i) => li.classList.toggle("active", i === next));
  } else if (e.key === "Enter") {
    e.preventDefault();
    if (at >= 0 && !list.hidden) items[at].dispatchEvent(new MouseEvent("mousedown"));
    else pickGoal($("goal").value.trim());
  } else if (e.key === "Escape") {
    list.hidden = true;
  }
}

// ---- browse ------------------------------------------------------------------

let browseSeq = 0;

async function runAround() {
  const seq = ++browseSeq;
  $("around").value = state.around;
  $("radius").textContent = state.radius;
  const summary = $("browse-summary");
  if (!state.around) {
    summary.textContent = "Name an object's label, or click one in a tree.";
    return;
  }
  const q = `label=${encodeURIComponent(state.around)}&radius=${state.radius}`;
  summary.textContent = "…";
  try {
    const [list, svg] = await Promise.all([apiJson(`/api/around?${q}`), api(`/api/around.svg?${q}`)]);
    if (seq !== browseSeq) return;
    summary.textContent = `${list.units.length} ${list.units.length === 1 ? "unit" : "units"} within ${state.radius} ${state.radius === 1 ? "step" : "steps"} of ${state.around}`;
    showPicture($("browse-picture"), svg, $("browse-details"));
  } catch (e) {
    if (seq !== browseSeq) return;
    summary.replaceChildren(el("span", { class: "error" }, e.message));
    $("browse-picture").replaceChildren();
  }
}

// ---- the experiment ------------------------------------------------------------

let experimentSeq = 0;

async function runExperiment() {
  const seq = ++experimentSeq;
  const table = $("experiment");
  $("experiment-summary").textContent = "Running every goal with the five algorithms…";
  try {
    const path = `/api/experiment${state.paper ? "?paper=1" : ""}`;
    const text = kitchenChanged() ? await api(path, { kitchen: kitchenObjects() }) : await api(path);
    if (seq !== experimentSeq) return;
    const rows = text.split("\n").filter((l) => l).map((l) => JSON.parse(l));
    const algorithms = info.experiment_algorithms;
    const goals = [];
    const cells = new Map();
    for (const r of rows) {
      const key = JSON.stringify(r.goal_object);
      if (!cells.has(key)) { cells.set(key, new Map()); goals.push(r); }
      cells.get(key).set(r.algorithm, r);
    }
    const head = el("tr", {}, el("th", {}, "goal"), ...algorithms.map((a) => el("th", {}, a)));
    const body = goals.map((g) => el("tr", {}, el("th", { class: "goal" }, g.goal),
      ...algorithms.map((a) => {
        const r = cells.get(JSON.stringify(g.goal_object)).get(a);
        if (!r) return el("td", {}, "");
        const text = r.units === null ? "cannot" : `${r.units}${r.executable ? "" : " ✗"}`;
        return el("td", {
          class: r.units === null ? "no" : r.executable ? "yes" : "bad",
          title: r.why || `${r.units} units, probability ${probability(r.probability)}, ${r.time_ms} ms`,
        }, el("a", { href: "#", onclick: (e) => {
          e.preventDefault();
          state.goal = r.goal; state.goalObject = r.goal_object; state.algorithm = a; state.view = "tree";
          update();
        } }, text));
      })));
    table.replaceChildren(el("thead", {}, head), el("tbody", {}, ...body));
    $("experiment-summary").textContent = `${goals.length} goals × ${algorithms.length} algorithms (${state.paper ? "paper mode" : "sound"}): units in each tree, ✗ not executable; click a cell for its tree.`;
  } catch (e) {
    if (seq !== experimentSeq) return;
    $("experiment-summary").replaceChildren(el("span", { class: "error" }, e.message));
  }
}

// ---- putting it together --------------------------------------------------------

function update() {
  writeHash();
  $("goal").value = state.goal;
  $("algorithm").value = state.algorithm;
  $("paper").checked = state.paper;
  for (const v of ["tree", "browse", "experiment"]) {
    $(`view-${v}`).hidden = state.view !== v;
    $(`tab-${v}`).classList.toggle("active", state.view === v);
  }
  renderKitchen();
  if (state.view === "tree") runSearch();
  else if (state.view === "browse") runAround();
  else runExperiment();
}

async function start() {
  readHash();
  info = await apiJson("/api/info");
  $("data-name").textContent = `${info.name}: ${info.units} units, ${info.objects} objects`;
  const algorithms = $("algorithm");
  for (const a of info.algorithms) {
    if (a.available) algorithms.append(el("option", { value: a.name }, a.name + (a.paper ? " (paper)" : "")));
  }
  const goals = await apiJson("/api/goals");
  const menu = $("goal-list");
  goals.forEach((g, i) => menu.append(el("option", { value: String(i) }, g.label)));
  menu.addEventListener("change", () => {
    const g = goals[Number(menu.value)];
    menu.value = "";
    if (g) pickGoal(g.label, g);
  });
  kitchen = await apiJson("/api/kitchen");
  $("goal").addEventListener("input", () => {
    clearTimeout(suggestTimer);
    suggestTimer = setTimeout(suggest, 120);
  });
  $("goal").addEventListener("keydown", goalKeys);
  $("goal").addEventListener("blur", () => { $("suggestions").hidden = true; });
  algorithms.addEventListener("change", () => { state.algorithm = algorithms.value; update(); });
  $("paper").addEventListener("change", () => { state.paper = $("paper").checked; update(); });
  $("kitchen-filter").addEventListener("input", renderKitchen);
  $("add-asked").addEventListener("click", addAsked);
  $("schedule-run").addEventListener("click", runSchedule);
  $("kitchen-reset").addEventListener("click", () => { state.off.clear(); state.add = []; update(); });
  for (const v of ["tree", "browse", "experiment"]) {
    $(`tab-${v}`).addEventListener("click", () => { state.view = v; update(); });
  }
  $("around").addEventListener("change", () => { state.around = $("around").value.trim(); update(); });
  $("radius-more").addEventListener("click", () => { state.radius = Math.min(20, state.radius + 1); update(); });
  $("radius-less").addEventListener("click", () => { state.radius = Math.max(1, state.radius - 1); update(); });
  setUpPicture($("tree-picture"));
  setUpPicture($("browse-picture"));
  window.addEventListener("hashchange", () => { readHash(); update(); });
  update();
}

start().catch((e) => {
  document.body.prepend(el("p", { class: "error" }, `The page could not start: ${e.message}`));
});
