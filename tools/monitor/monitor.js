// The monitor page's script: one WebSocket to the server that served the
// page; binary messages are drawn views, text messages the run's status.
"use strict";
const VIEWS = ["observation", "goal", "map", "topdown"];
const CAPTIONS = ["observation, worker grid, waypoint", "goal", "memory proxy map", "top-down (ground truth)"];
const panes = [];  // per pane: {root, title, imgs, urls}

function pane(i) {
  while (panes.length <= i) {
    const n = panes.length;
    const root = document.createElement("div");
    root.className = "pane";
    root.id = "pane-" + n;
    const title = document.createElement("h2");
    title.textContent = "pane " + n + ": waiting for an episode";
    const views = document.createElement("div");
    views.className = "views";
    const imgs = VIEWS.map((v, k) => {
      const fig = document.createElement("figure");
      const img = document.createElement("img");
      img.id = "pane-" + n + "-" + v;
      img.alt = v;
      img.dataset.frames = "0";
      const cap = document.createElement("figcaption");
      cap.textContent = CAPTIONS[k];
      fig.append(img, cap);
      views.append(fig);
      return img;
    });
    root.append(title, views);
    document.getElementById("panes").append(root);
    panes.push({ root, title, imgs, urls: VIEWS.map(() => null) });
  }
  return panes[i];
}

function showView(buf) {
  const bytes = new DataView(buf);
  const p = pane(bytes.getUint8(0));
  const v = bytes.getUint8(1);
  if (v >= VIEWS.length) return;
  const url = URL.createObjectURL(new Blob([new Uint8Array(buf, 10)], { type: "image/jpeg" }));
  const img = p.imgs[v];
  img.src = url;
  img.dataset.frames = String(Number(img.dataset.frames) + 1);
  img.dataset.episode = String(bytes.getBigUint64(2, true));
  if (p.urls[v]) URL.revokeObjectURL(p.urls[v]);
  p.urls[v] = url;
}

function showStatus(s) {
  document.getElementById("title").textContent = "FeudalNav monitor: " + s.graph;
  document.getElementById("total").textContent = s.episodes > 0 ? s.episodes : "?";  // 0: not known here (a tapped run)
  document.getElementById("finished").textContent = s.finished;
  const known = (v) => typeof v === "number";
  document.getElementById("success").textContent = s.finished && known(s.success) ? (100 * s.success).toFixed(1) + " %" : "-";
  document.getElementById("spl").textContent = s.finished && known(s.spl) ? s.spl.toFixed(3) : "-";
  s.panes.forEach((q, i) => {
    const p = pane(i);
    if (q.episode < 0) return;
    let t = "pane " + i + ": episode " + q.episode + " at tick " + q.tick;
    const metres = (v) => (typeof v === "number" ? v.toFixed(1) : "?");
    if (q.actions !== undefined)
      t += " (" + q.actions + " actions taken), " + metres(q.path) + " m walked, " + metres(q.geodesic) + " m to go" +
           (q.finished ? " (finished)" : "");
    p.title.textContent = t;
  });
}

function connect() {
  const state = document.getElementById("state");
  const ws = new WebSocket("ws://" + location.host + "/ws");
  ws.binaryType = "arraybuffer";
  ws.onopen = () => { state.textContent = "live"; state.className = "open"; };
  ws.onclose = () => { state.textContent = "disconnected (the run ended?)"; state.className = "closed"; };
  ws.onmessage = (e) => {
    if (typeof e.data === "string") showStatus(JSON.parse(e.data));
    else showView(e.data);
  };
}
connect();
