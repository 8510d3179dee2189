// The langmap console page: draws each frame the console sends (the robot, its path, the place
// graph, the map's nodes with opacity by mass), lists the direction, peers and errors, sends
// directions, and shows the policy's questions with a button per option that answers it. Only the newest frame is drawn, once per animation frame: the page skips what it
// has no time for and never falls behind the stream.
"use strict";

const $ = (id) => document.getElementById(id);
const esc = (s) => String(s).replace(/[&<>"']/g, (c) => ({"&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;"}[c]));
const fmt = (v, d = 2) => (typeof v === "number" ? v.toFixed(d) : "–");

let socket = null;
let pending = null;          // the newest frame not yet drawn
let shown = null;            // the frame on screen
let bounds = null;           // [minx, miny, maxx, maxy] of everything drawn so far (only grows)
let parse = null;
let maxDirection = 2000;
let drawn = 0;

function connect() {
  const url = (location.protocol === "https:" ? "wss://" : "ws://") + location.host + "/ws";
  socket = new WebSocket(url);
  socket.onopen = () => { $("connection").textContent = "connected"; $("connection").className = "ok"; };
  socket.onclose = (event) => {
    $("connection").textContent = "disconnected" + (event.reason ? ": " + event.reason : "") + "; retrying";
    $("connection").className = "bad";
    setTimeout(connect, 1000);
  };
  socket.onmessage = (event) => {
    let message;
    try { message = JSON.parse(event.data); } catch (e) { notice("error", "unreadable message from the console"); return; }
    handle(message);
  };
}

function handle(m) {
  switch (m.type) {
    case "hello":
      $("robot-name").textContent = "robot " + m.robot;
      maxDirection = m.max_direction;
      break;
    case "frame":
      pending = m;
      requestAnimationFrame(draw);
      break;
    case "action":
      if (shown && shown.live) { shown.action = m.action; drawAction(shown); showSdcs(); }
      break;
    case "parse": parse = m; showSdcs(); break;
    case "peers": showPeers(m); break;
    case "errors": showErrors(m.errors); break;
    case "question": showQuestion(m); break;
    case "notice": notice(m.level, m.text); break;
  }
}

function notice(level, text) {
  const box = $("notices");
  const p = document.createElement("p");
  p.className = level;
  p.textContent = text;
  box.prepend(p);
  while (box.children.length > 5) box.lastChild.remove();
}

// ---------------------------------------------------------------- drawing

function grow(x, y) {
  if (!isFinite(x) || !isFinite(y)) return;
  if (!bounds) bounds = [x, y, x, y];
  bounds = [Math.min(bounds[0], x), Math.min(bounds[1], y), Math.max(bounds[2], x), Math.max(bounds[3], y)];
}

function draw() {
  if (!pending) return;
  const f = pending;
  pending = null;
  shown = f;
  drawn += 1;
  const places = new Map(f.places.nodes.map((n) => [n[0], n]));
  for (const n of f.places.nodes) grow(n[1], n[2]);
  for (const n of f.nodes) if (n.mass >= 0.05) grow(n.x, n.y);
  grow(f.robot.x, f.robot.y);
  const pad = 1.0;
  const [x0, y0, x1, y1] = bounds;
  // the world group flips y (map frame: y left, up on screen)
  $("map").setAttribute("viewBox", `${x0 - pad} ${-(y1 + pad)} ${x1 - x0 + 2 * pad} ${y1 - y0 + 2 * pad}`);

  let d = "";
  for (const [a, b] of f.places.edges) {
    const p = places.get(a), q = places.get(b);
    if (p && q) d += `M${p[1]} ${p[2]}L${q[1]} ${q[2]}`;
  }
  $("edges").setAttribute("d", d);
  $("places").innerHTML = f.places.nodes.map((n) =>
    `<circle class="place${n[3] ? " frontier" : ""}${n[0] === f.places.visited ? " visited" : ""}" cx="${n[1]}" cy="${n[2]}" r="0.12"><title>${esc(n[0])}${n[3] ? " (frontier)" : ""}</title></circle>`).join("");
  $("trail").setAttribute("points", f.trail.map((p) => p.join(",")).join(" "));

  let regions = "", nodes = "", hyps = 0, observed = 0;
  for (const n of f.nodes) {
    const opacity = (0.1 + 0.9 * n.mass).toFixed(3);
    const title = `<title>${esc(n.label)} ${esc(n.id)} (${n.status}, mass ${n.mass.toFixed(2)})</title>`;
    if (n.status === "hypothesized") hyps += 1; else observed += 1;
    if (n.extent) {
      regions += `<polygon class="region ${n.status}" points="${n.extent.map((p) => p.join(",")).join(" ")}" fill-opacity="${(0.25 * n.mass).toFixed(3)}" stroke-opacity="${opacity}">${title}</polygon>`;
    }
    nodes += `<g class="node ${n.status} ${n.kind}" opacity="${opacity}" data-label="${esc(n.label)}" data-mass="${n.mass}">` +
      `<ellipse class="cov" cx="${n.x}" cy="${n.y}" rx="${n.rx}" ry="${n.ry}" transform="rotate(${n.angle} ${n.x} ${n.y})"></ellipse>` +
      `<circle class="dot" cx="${n.x}" cy="${n.y}" r="0.15"></circle>${title}</g>`;
  }
  $("regions").innerHTML = regions;
  $("nodes").innerHTML = nodes;

  const r = f.robot, robot = $("robot");
  robot.setAttribute("transform", `translate(${r.x} ${r.y}) rotate(${(r.theta * 180 / Math.PI).toFixed(2)})`);
  robot.dataset.x = r.x; robot.dataset.y = r.y; robot.dataset.theta = r.theta;
  const cov = $("robot-cov");
  cov.setAttribute("rx", r.rx); cov.setAttribute("ry", r.ry);
  cov.setAttribute("transform", `rotate(${(r.angle - r.theta * 180 / Math.PI).toFixed(2)})`);
  drawAction(f);

  $("seq").textContent = `${f.seq} (observation ${f.observation_seq})`;
  $("particles").textContent = f.particles;
  $("ess").textContent = fmt(f.ess, 1);
  $("robot-pose").textContent = `x ${fmt(r.x)} y ${fmt(r.y)} θ ${fmt(r.theta)}`;
  $("hyp-count").textContent = hyps;
  $("obs-count").textContent = observed;
  document.body.dataset.frames = drawn;

  const slider = $("slider");
  slider.min = f.first; slider.max = f.last;
  if (f.live) slider.value = f.last;
  $("slider-label").textContent = f.live ? `live: update ${f.index} (${f.first}–${f.last} kept)` : `looking back: update ${f.index} of ${f.first}–${f.last}`;
  $("live").disabled = f.live;
  showSdcs();
}

function drawAction(f) {
  const a = f.action;
  const places = new Map(f.places.nodes.map((n) => [n[0], n]));
  const points = a ? a.path.map((id) => places.get(id)).filter((p) => p).map((p) => `${p[1]},${p[2]}`) : [];
  if (points.length === 1) points.unshift(`${f.robot.x},${f.robot.y}`);
  $("action-path").setAttribute("points", points.join(" "));
  $("action").textContent = a ? `${a.kind}${a.target ? " to " + a.target : ""}${a.landmark ? " (" + a.landmark + ")" : ""}, clause ${a.sdc_index + 1}` : "–";
}

// ---------------------------------------------------------------- the side panel

function showSdcs() {
  if (!parse) return;
  const a = shown && shown.action && shown.action.command_id === parse.command_id ? shown.action : null;
  const rows = parse.sdcs.map((s, i) => {
    const words = Object.entries(s).map(([k, v]) => `<b>${esc(k)}</b> ${esc(Array.isArray(v) ? v.join("; ") : v)}`).join(", ");
    return `<div class="sdc${a && a.sdc_index === i ? " current" : ""}" data-index="${i}">${i + 1}. ${words || "<i>empty</i>"}</div>`;
  }).join("");
  const warnings = parse.warnings.map((w) => `<p class="warning">⚠ ${esc(w)}</p>`).join("");
  const said = (parse.said || []).map((u) => `<p class="said">then (${esc(u.kind)}): “${esc(u.text)}”</p>`).join("");
  $("parse").innerHTML = `<p>“${esc(parse.text)}”</p>${rows}${warnings}${said}`;
}

function showPeers(m) {
  const names = new Set([...m.alive, ...Object.keys(m.status)]);
  $("peers").innerHTML = [...names].sort().map((name) => {
    const s = m.status[name];
    const alive = m.alive.includes(name);
    return `<li class="${alive ? "alive" : "gone"}">${alive ? "●" : "○"} ${esc(name)}${s ? ` <span class="event">${esc(s.event)}</span>` : ""}</li>`;
  }).join("") || `<li class="muted">none</li>`;
}

function showQuestion(q) {
  const box = $("question");
  box.hidden = false;
  box.className = q.open ? "open" : "closed";
  box.dataset.questionId = q.question_id;
  const buttons = q.options.map((o, i) =>
    `<button type="button" class="option" data-index="${i}"${q.open ? "" : " disabled"}>${esc(o.description)}</button>`).join("");
  const outcome = q.open ? "" : `<p class="outcome">${q.outcome === "no answer" ? "no answer: the robot went on with its best guess" : "answered: " + esc(q.outcome)}</p>`;
  box.innerHTML = `<p class="asks">the robot asks: ${esc(q.text)}</p><div class="options">${buttons}</div>${outcome}`;
  box.querySelectorAll("button.option").forEach((button) => button.addEventListener("click", () => {
    send({type: "answer", question_id: q.question_id, text: q.options[Number(button.dataset.index)].description});
  }));
}

function showErrors(errors) {
  $("errors").innerHTML = errors.map((e) =>
    `<li>${esc(e.component)}: ${esc(e.key)}${e.field ? " " + esc(e.field) : ""}: ${esc(e.reason)}</li>`).join("") || `<li class="muted">none</li>`;
}

// ---------------------------------------------------------------- input

function send(message) {
  if (!socket || socket.readyState !== WebSocket.OPEN) { notice("error", "not connected to the console"); return; }
  socket.send(JSON.stringify(message));
}

$("say").addEventListener("submit", (event) => {
  event.preventDefault();
  const text = $("direction").value;
  if (!text.trim()) { notice("error", "type a direction first"); return; }
  // the console refuses it too, naming the limit; saying so here saves the round trip
  if (text.length > maxDirection) { notice("error", `direction refused: text is ${text.length} characters, more than the ${maxDirection} allowed`); return; }
  send({type: "say", text});
});
$("slider").addEventListener("input", (event) => send({type: "seek", index: Number(event.target.value)}));
$("live").addEventListener("click", () => send({type: "live"}));

connect();
