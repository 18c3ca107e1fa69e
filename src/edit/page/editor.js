// kao edit's page: draws the state the server sends (points, suggestions, outlines, problems),
// lets the user drag and place points, and asks for the rendered view when the face changes.
"use strict";

let state = null;
let selected = null;  // the point to place next: {name, photo}
const view = { yaw: 0, pitch: 0, kind: "textured", expression: "", weight: 0 };
let viewBusy = false, viewWanted = false;
const $ = (id) => document.getElementById(id);
const SVG = "http://www.w3.org/2000/svg";

// The session's token, from the page's own address (the one kao edit prints): every API request
// carries it in X-Kao-Token. When the server refuses it (kao edit was started again), the page
// loads its address again, which the server answers with its notice to open the printed one.
const token = new URLSearchParams(location.search).get("token") || "";
let tokenRefused = false;

// An API request with the token; a POST's body is always JSON. Null when the token is refused.
async function call(method, path, body) {
  const headers = { "X-Kao-Token": token };
  if (method === "POST") headers["Content-Type"] = "application/json";
  const res = await fetch(path, { method, headers, body: method === "POST" ? JSON.stringify(body || {}) : undefined });
  if (res.status === 403 && (res.headers.get("Content-Type") || "").startsWith("application/json")) {
    const json = await res.clone().json();
    if (json.token_refused) {
      tokenRefused = true;  // nothing here is the running session's: leave without asking
      location.reload();
      return null;
    }
  }
  return res;
}

let requestsOut = 0;  // the page is busy (data-busy) while any request is out
async function api(method, path, body) {
  document.body.dataset.busy = String(++requestsOut);
  try {
    const res = await call(method, path, body);
    if (!res) return;
    const json = await res.json();
    if (!res.ok) { showProblem(json.error || res.statusText); return; }
    setState(json);
  } finally {
    if (--requestsOut === 0) delete document.body.dataset.busy;
    else document.body.dataset.busy = String(requestsOut);
  }
}

// An image of the API (a photo, the view) shown in `img` through a blob: URL (an <img src> could
// not carry the token); resolves once it is shown, or at once when the server answers no image.
async function showImage(img, path) {
  const res = await call("GET", path);
  if (!res || !res.ok) return;
  const url = URL.createObjectURL(await res.blob());
  await new Promise((resolve) => { img.onload = img.onerror = resolve; img.src = url; });
  if (img.dataset.url) URL.revokeObjectURL(img.dataset.url);
  img.dataset.url = url;
}

function showProblem(message) {
  const div = document.createElement("div");
  div.textContent = message;
  $("problems").appendChild(div);
}

function landmark(name) { return state.landmarks.find((l) => l.name === name); }

function setState(s) {
  if (state && s.generation < state.generation) return;  // an answer overtaken by a newer one
  const rebuilt = !state || s.generation !== state.generation;
  state = s;
  $("face-name").textContent = s.name;
  $("file").textContent = s.file;
  $("undo").disabled = !s.can_undo;
  $("redo").disabled = !s.can_redo;
  $("status").textContent = (s.dirty ? "unsaved changes" : "saved") +
      (s.built ? ` · built in ${s.build_seconds.toFixed(2)} s` : "") +
      (s.built && !s.head_fitted ? (s.refitting ? " · fitting the head" : " · head refit pending") : "");
  $("status").className = s.dirty ? "dirty" : "";
  $("side-shows").textContent = `(shows the subject's ${s.photos.side.shows})`;
  $("side-view").dataset.yaw = s.photos.side.shows === "right" ? "-90" : "90";
  const select = $("expression");
  if (select.options.length === 1)
    for (const name of s.expressions) select.add(new Option(name, name));
  if (selected && !s.to_place.some((p) => p.name === selected.name && p.photo === selected.photo)) selected = null;
  if (!selected && s.to_place.length) selected = s.to_place[0];
  drawPhotos();
  drawLists();
  if (rebuilt) requestView();
  scheduleRefit();
}

// A move rebuilds at once with the fitted head kept; the head is fitted to the points again
// (a second or two, in the server's background: moves and views go on) once they have rested for
// a moment. The refit's answer comes when it is done; one at a time.
let refitTimer = null, refitOut = false;
function scheduleRefit() {
  clearTimeout(refitTimer);
  if (!state.built || state.head_fitted || refitOut) return;
  refitTimer = setTimeout(async () => {
    refitOut = true;
    try { await api("POST", "/api/refit"); } finally { refitOut = false; }
    scheduleRefit();  // points moved while it fitted: once more when they rest
  }, 1500);
}

// --- the photos ---------------------------------------------------------------------------------

// Each photo's zoom and pan (screen pixels of the fitted photo): the wheel zooms about the cursor,
// dragging with the middle button or with Alt held pans, a double click fits the photo again.
// Markers and labels keep their screen size, so crowded places (lips, nose) come apart.
const zoom = { front: { z: 1, x: 0, y: 0 }, side: { z: 1, x: 0, y: 0 } };

function applyZoom(photo) {
  const v = zoom[photo];
  const inner = $("photo-" + photo).parentElement;
  inner.style.transform = `translate(${v.x}px, ${v.y}px) scale(${v.z})`;
  inner.parentElement.classList.toggle("zoomed", v.z > 1);
}

// Image pixels per screen pixel on a photo, at its zoom.
function scaleOf(photo) {
  const img = $("photo-" + photo);
  return img.clientWidth ? state.photos[photo].width / img.clientWidth / zoom[photo].z : 1;
}

for (const photo of ["front", "side"]) {
  const panel = $("panel-" + photo), v = zoom[photo];
  panel.addEventListener("wheel", (e) => {
    e.preventDefault();
    const box = panel.querySelector(".photo-frame").getBoundingClientRect();
    const cx = e.clientX - box.left, cy = e.clientY - box.top;
    const z = Math.min(Math.max(v.z * Math.exp(-e.deltaY * 0.002), 1), 16);
    v.x = cx - (cx - v.x) * (z / v.z);
    v.y = cy - (cy - v.y) * (z / v.z);
    v.z = z;
    if (z === 1) v.x = v.y = 0;
    applyZoom(photo);
    if (state) drawPhotos();
  }, { passive: false });
  let pan = null;
  panel.addEventListener("pointerdown", (e) => {
    if (e.button !== 1 && !(e.button === 0 && e.altKey)) return;
    e.preventDefault();
    pan = { x: e.clientX - v.x, y: e.clientY - v.y };
    panel.setPointerCapture(e.pointerId);
  });
  panel.addEventListener("pointermove", (e) => {
    if (!pan) return;
    v.x = e.clientX - pan.x;
    v.y = e.clientY - pan.y;
    applyZoom(photo);
  });
  panel.addEventListener("pointerup", () => { pan = null; });
  panel.addEventListener("dblclick", (e) => {
    if (e.target.closest(".marker")) return;
    Object.assign(v, { z: 1, x: 0, y: 0 });
    applyZoom(photo);
    if (state) drawPhotos();
  });
}

function svgPoint(svg, event) {
  const p = svg.createSVGPoint();
  p.x = event.clientX;
  p.y = event.clientY;
  return p.matrixTransform(svg.getScreenCTM().inverse());
}

function el(name, attrs, parent) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

function drawPhotos() {
  for (const photo of ["front", "side"]) {
    const p = state.photos[photo], svg = $("svg-" + photo), k = scaleOf(photo);
    svg.setAttribute("viewBox", `0 0 ${p.width} ${p.height}`);
    svg.setAttribute("preserveAspectRatio", "none");
    svg.replaceChildren();
    if (p.outline.length) {
      const d = p.outline.map((s) => `M${s[0].toFixed(1)},${s[1].toFixed(1)}L${s[2].toFixed(1)},${s[3].toFixed(1)}`).join("");
      el("path", { d, class: "outline", "stroke-width": 1.5 * k }, svg);
    }
    for (const [name, xy] of Object.entries(p.predicted)) {
      const next = selected && selected.name === name && selected.photo === photo;
      el("circle", { cx: xy[0], cy: xy[1], r: (next ? 9 : 5) * k, "stroke-width": (next ? 2.5 : 1.6) * k,
                     class: "suggestion" + (next ? " next" : ""), "data-name": name }, svg);
    }
    for (const [name, xy] of Object.entries(p.points)) drawMarker(svg, photo, name, xy, k);
  }
  drawProblems();
}

function drawMarker(svg, photo, name, xy, k) {
  const l = landmark(name);
  const bad = state.problems.some((q) => q.landmark === name && (q.photo === photo || q.photo === ""));
  const g = el("g", { class: "marker" + (bad ? " problem" : ""), id: `${photo}-${name}`, "data-name": name,
                      transform: `translate(${xy[0]},${xy[1]})` }, svg);
  el("circle", { r: 4.5 * k, "stroke-width": 1 * k }, g);
  const label = el("text", { x: 6 * k, y: -5 * k, "font-size": 10 * k, "stroke-width": 2 * k }, g);
  label.textContent = name;
  const title = el("title", {}, g);
  title.textContent = `${name}: ${l ? l.description : ""}\n${l ? l.attributes.join(", ") : ""}`;
  g.addEventListener("pointerdown", (e) => startDrag(e, svg, g, photo, name));
  g.addEventListener("mouseenter", () => showInfo(name));
}

// A landmark's description and its attributes [S2.1-S2.5] in the side panel.
function showInfo(name) {
  const l = landmark(name);
  if (l) $("point-info").textContent = `${name}: ${l.description} · ${l.attributes.join(", ")}`;
}

function startDrag(event, svg, g, photo, name) {
  event.preventDefault();
  g.setPointerCapture(event.pointerId);
  g.classList.add("dragging");
  let at = null;
  const move = (e) => {
    at = svgPoint(svg, e);
    g.setAttribute("transform", `translate(${at.x},${at.y})`);
  };
  const up = (e) => {
    g.removeEventListener("pointermove", move);
    g.removeEventListener("pointerup", up);
    g.classList.remove("dragging");
    if (at) api("POST", "/api/move", { photo, name, x: at.x, y: at.y });
  };
  g.addEventListener("pointermove", move);
  g.addEventListener("pointerup", up);
}

// A click on a photo places the selected point there (when it belongs on that photo).
for (const photo of ["front", "side"]) {
  $("svg-" + photo).addEventListener("click", (e) => {
    if (e.altKey || !selected || selected.photo !== photo || e.target.closest(".marker")) return;
    const at = svgPoint($("svg-" + photo), e);
    api("POST", "/api/move", { photo, name: selected.name, x: at.x, y: at.y });
  });
}

// Each problem beside the point it names, on its photo; the others in the side panel.
function drawProblems() {
  document.querySelectorAll(".point-error").forEach((e) => e.remove());
  $("problems").replaceChildren();
  for (const q of state.problems) {
    const photo = q.photo || (q.landmark && state.photos.front.points[q.landmark] ? "front" : "side");
    const xy = q.landmark && state.photos[photo].points[q.landmark];
    if (!xy) { showProblem(q.message); continue; }
    // On the photo's frame (not zoomed with it), at the point's place on screen.
    const k = scaleOf(photo), img = $("photo-" + photo), v = zoom[photo];
    const box = document.createElement("div");
    box.className = "point-error";
    box.dataset.landmark = q.landmark;
    box.dataset.photo = photo;
    box.textContent = q.message;
    const w = img.clientWidth * v.z, h = img.clientHeight * v.z;
    const x = Math.min(Math.max(xy[0] / k, -40), w + 40) + v.x, y = Math.min(Math.max(xy[1] / k, -40), h + 40) + v.y;
    box.style.left = `${x + 10}px`;
    box.style.top = `${y + 10}px`;
    img.parentElement.parentElement.appendChild(box);
  }
  $("warnings").replaceChildren(...state.warnings.map((w) => Object.assign(document.createElement("div"), { textContent: "warning: " + w })));
}

function drawLists() {
  $("to-place-count").textContent = state.to_place.length ? `(${state.to_place.length})` : "(all placed)";
  const list = $("to-place");
  list.replaceChildren();
  for (const p of state.to_place) {
    const li = document.createElement("li");
    const l = landmark(p.name);
    li.textContent = `${p.name} (${p.photo}): ${l.description}`;
    li.title = l.attributes.join(", ");
    if (selected && selected.name === p.name && selected.photo === p.photo) li.className = "selected";
    li.addEventListener("click", () => { selected = p; showInfo(p.name); drawPhotos(); drawLists(); });
    list.appendChild(li);
  }
  const guess = selected && state.photos[selected.photo].predicted[selected.name];
  $("place-suggested").disabled = !guess;
}

$("place-suggested").addEventListener("click", () => {
  const guess = selected && state.photos[selected.photo].predicted[selected.name];
  if (guess) api("POST", "/api/move", { photo: selected.photo, name: selected.name, x: guess[0], y: guess[1] });
});

// --- the view -----------------------------------------------------------------------------------

function viewUrl() {
  const q = new URLSearchParams({ yaw: view.yaw.toFixed(1), pitch: view.pitch.toFixed(1), view: view.kind,
                                  expression: view.expression, weight: view.weight, g: state.generation });
  return "/api/view.png?" + q.toString();
}

// One view request at a time; a change while one is out asks again when it is back.
function requestView() {
  if (!state) return;
  $("angles").textContent = `yaw ${view.yaw.toFixed(0)}°, pitch ${view.pitch.toFixed(0)}°`;
  const img = $("view");
  if (!state.built) {  // the last view stays, marked as not the current points'
    $("view-note").textContent = state.to_place.length ? `${state.to_place.length} points still to place`
                                                      : "the face cannot be built: see the problem on the photo";
    if (!viewBusy) img.dataset.state = "ready";
    return;
  }
  $("view-note").textContent = "";
  img.dataset.state = "loading";  // "ready" once the view asked for last is shown
  if (viewBusy) { viewWanted = true; return; }
  viewBusy = true;
  const generation = state.generation;
  showImage(img, viewUrl()).finally(() => {
    viewBusy = false;
    img.dataset.generation = generation;
    if (viewWanted) { viewWanted = false; requestView(); }
    else img.dataset.state = "ready";
  });
}

{
  let drag = null;
  const box = $("view-box");
  box.addEventListener("pointerdown", (e) => { drag = { x: e.clientX, y: e.clientY }; box.setPointerCapture(e.pointerId); });
  box.addEventListener("pointermove", (e) => {
    if (!drag) return;
    view.yaw = ((view.yaw - (e.clientX - drag.x) * 0.5 + 540) % 360) - 180;
    view.pitch = Math.max(-85, Math.min(85, view.pitch + (e.clientY - drag.y) * 0.5));
    drag = { x: e.clientX, y: e.clientY };
    requestView();
  });
  box.addEventListener("pointerup", () => { drag = null; });
}
document.querySelectorAll("[data-yaw]").forEach((b) => b.addEventListener("click", () => {
  view.yaw = Number(b.dataset.yaw);
  view.pitch = Number(b.dataset.pitch);
  requestView();
}));
$("view-kind").addEventListener("change", (e) => { view.kind = e.target.value; requestView(); });
$("expression").addEventListener("change", (e) => { view.expression = e.target.value; requestView(); });
$("weight").addEventListener("input", (e) => {
  view.weight = Number(e.target.value);
  $("weight-value").textContent = view.weight.toFixed(2);
  requestView();
});

// --- undo, redo, save, leaving ------------------------------------------------------------------

$("undo").addEventListener("click", () => api("POST", "/api/undo"));
$("redo").addEventListener("click", () => api("POST", "/api/redo"));
$("save").addEventListener("click", () => api("POST", "/api/save"));
document.addEventListener("keydown", (e) => {
  if (!(e.ctrlKey || e.metaKey)) return;
  const key = e.key.toLowerCase();
  if (key === "z" && !e.shiftKey) api("POST", "/api/undo");
  else if ((key === "z" && e.shiftKey) || key === "y") api("POST", "/api/redo");
  else if (key === "s") api("POST", "/api/save");
  else return;
  e.preventDefault();
});
window.addEventListener("beforeunload", (e) => {
  if (state && state.dirty && !tokenRefused) { e.preventDefault(); e.returnValue = ""; }
});
window.addEventListener("resize", () => state && drawPhotos());
for (const photo of ["front", "side"]) {
  $("photo-" + photo).addEventListener("load", () => state && drawPhotos());
  showImage($("photo-" + photo), "/api/photo/" + photo);
}

api("GET", "/api/state");
