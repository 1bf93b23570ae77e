// robosoccer web viewer: plays the match embedded in #match-data on #canvas.
// Payload layout: robosoccer/webviewer/page.py (mm, mrad, ms integers; columnar frames).
// World frame: x along the pitch (right on screen), y across (up on screen), origin centre spot.
"use strict";
(function () {
  const data = JSON.parse(document.getElementById("match-data").textContent);
  const F = data.frames;
  const n = F.t.length;
  const C = data.colours;
  const MARGIN = 0.1; // m shown beyond the walls, as the Python Renderer
  const SPEEDS = [0.25, 0.5, 1, 2, 4, 8];

  const $ = (id) => document.getElementById(id);
  const canvas = $("canvas");
  const ctx = canvas.getContext("2d");
  const playButton = $("play");
  const speedSelect = $("speed");
  const timeline = $("timeline");
  const eventList = $("events");
  const detail = $("detail");

  const mm = (v) => (v === null || v === undefined ? null : v / 1000);
  const pitch = {};
  for (const key of Object.keys(data.pitch)) pitch[key] = mm(data.pitch[key]);
  const hl = pitch.length / 2;
  const hw = pitch.width / 2;
  const wl = hl + pitch.border;
  const ww = hw + pitch.border;
  const viewW = 2 * (wl + MARGIN);
  const viewH = 2 * (ww + MARGIN);
  const shape = (pts) => pts.map(([x, y]) => [mm(x), mm(y)]);
  const robotShape = {
    pieces: data.robot.pieces.map(shape),
    loops: data.robot.loops.map(shape),
    marker: shape(data.robot.marker),
    extent: mm(data.robot.extent),
    labelOffset: mm(data.robot.label_offset),
  };
  const ballRadius = mm(data.ball_radius);
  const events = data.events
    .map((e, i) => ({ e, i, t: typeof e.t === "number" ? e.t : 0 }))
    .sort((a, b) => a.t - b.t || a.i - b.i);

  let idx = 0;
  let time = F.t[0] / 1000;
  let playing = false;
  let speed = 1;
  let lastNow = null;
  let selected = null; // roster index
  let scale = 1; // device px per m
  let pitchLayer = null;
  let pastEvents = -1;

  // -- time ---------------------------------------------------------------------------------
  function startTime() { return F.t[0] / 1000; }
  function endTime() { return F.t[n - 1] / 1000; }

  function indexAt(t) {
    // Last frame whose time is <= t (frame 0 before the start).
    const ms = t * 1000 + 1e-6;
    if (ms < F.t[0]) return 0;
    let lo = 0;
    let hi = n - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (F.t[mid] <= ms) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  function formatClock(seconds) {
    if (!Number.isFinite(seconds)) return "--:--";
    const whole = Math.max(0, Math.floor(seconds));
    const pad = (v) => String(v).padStart(2, "0");
    return pad(Math.floor(whole / 60)) + ":" + pad(whole % 60);
  }

  function halfName(half) {
    return half === 1 ? "1st half" : half === 2 ? "2nd half" : "half " + half;
  }

  function seekTime(t) {
    time = Math.min(Math.max(t, startTime()), endTime());
    show(indexAt(time));
  }

  function seekFrame(i) {
    const k = Math.min(Math.max(i | 0, 0), n - 1);
    time = F.t[k] / 1000;
    show(k);
  }

  function show(k) {
    idx = k;
    if (Number(timeline.value) !== k) timeline.value = String(k);
    render();
  }

  function setPlaying(on) {
    if (on && !playing) {
      if (time >= endTime()) seekFrame(0);
      playing = true;
      lastNow = null;
      window.requestAnimationFrame(loop);
    } else if (!on) {
      playing = false;
    }
    playButton.textContent = playing ? "\u275a\u275a Pause" : "\u25b6 Play";
    playButton.setAttribute("aria-label", playing ? "Pause" : "Play");
  }

  function loop(now) {
    if (!playing) { lastNow = null; return; }
    if (lastNow !== null) {
      time += ((now - lastNow) / 1000) * speed;
      if (time >= endTime()) { time = endTime(); setPlaying(false); }
      const k = indexAt(time);
      if (k !== idx) show(k); else renderHud();
    }
    lastNow = now;
    if (playing) window.requestAnimationFrame(loop);
  }

  // -- drawing ------------------------------------------------------------------------------
  function worldTransform(g) {
    g.setTransform(scale, 0, 0, -scale, g.canvas.width / 2, g.canvas.height / 2);
  }

  function toDevice(x, y) {
    return [canvas.width / 2 + x * scale, canvas.height / 2 - y * scale];
  }

  function teamColour(team) {
    return team === "cyan" ? C.cyan : team === "magenta" ? C.magenta : C.unknown_team;
  }

  function fillRect(g, x0, y0, x1, y1, colour) {
    g.fillStyle = colour;
    g.fillRect(Math.min(x0, x1), Math.min(y0, y1), Math.abs(x1 - x0), Math.abs(y1 - y0));
  }

  function ring(g, cx, cy, radius, width, a0, a1) {
    // Outer edge at radius, like the Renderer (lines lie inside what they bound).
    g.beginPath();
    g.arc(cx, cy, radius - width / 2, a0, a1);
    g.lineWidth = width;
    g.strokeStyle = C.line;
    g.stroke();
  }

  function disc(g, cx, cy, radius, fill, stroke, strokeWidth) {
    g.beginPath();
    g.arc(cx, cy, radius, 0, 2 * Math.PI);
    g.fillStyle = fill;
    g.fill();
    if (stroke) { g.lineWidth = strokeWidth; g.strokeStyle = stroke; g.stroke(); }
  }

  function line(g, x0, y0, x1, y1, width, colour) {
    g.beginPath();
    g.moveTo(x0, y0);
    g.lineTo(x1, y1);
    g.lineWidth = width;
    g.strokeStyle = colour;
    g.stroke();
  }

  function drawPitchLayer() {
    const layer = document.createElement("canvas");
    layer.width = canvas.width;
    layer.height = canvas.height;
    const g = layer.getContext("2d");
    g.fillStyle = C.outside;
    g.fillRect(0, 0, layer.width, layer.height);
    worldTransform(g);
    const lw = pitch.line_width;
    const px = 1 / scale;
    fillRect(g, -wl, -ww, wl, ww, C.border);
    fillRect(g, -hl, -hw, hl, hw, C.pitch);
    for (const side of [-1, 1]) {
      const gx = side * hl;
      const back = gx + side * pitch.goal_depth;
      const py = pitch.goal_width / 2 + pitch.post_radius;
      const postX = gx - side * pitch.post_radius;
      fillRect(g, gx, -py, back, py, C.goal_floor);
      g.globalAlpha = 0.45;
      for (let y = -py + 0.1; y < py - 0.05; y += 0.1) line(g, gx, y, back, y, px, C.net);
      for (let d = 0.1; d <= pitch.goal_depth + 1e-9; d += 0.1) line(g, gx + side * d, -py, gx + side * d, py, px, C.net);
      g.globalAlpha = 1;
      const frame = Math.max(px, 0.03);
      line(g, back, -py, back, py, frame, C.net);
      line(g, postX, -py, back, -py, frame, C.net);
      line(g, postX, py, back, py, frame, C.net);
    }
    // Touch and goal lines, halfway line, centre circle and spot.
    fillRect(g, -hl, hw - lw, hl, hw, C.line);
    fillRect(g, -hl, -hw, hl, -hw + lw, C.line);
    fillRect(g, -hl, -hw, -hl + lw, hw, C.line);
    fillRect(g, hl - lw, -hw, hl, hw, C.line);
    fillRect(g, -lw / 2, -hw, lw / 2, hw, C.line);
    ring(g, 0, 0, pitch.centre_circle_radius, lw, 0, 2 * Math.PI);
    disc(g, 0, 0, lw, C.line);
    for (const side of [-1, 1]) {
      const gx = side * hl;
      for (const [depth, width] of [[pitch.penalty_area_length, pitch.penalty_area_width],
                                    [pitch.goal_area_length, pitch.goal_area_width]]) {
        const inner = gx - side * depth;
        fillRect(g, inner, -width / 2, inner + side * lw, width / 2, C.line);
        fillRect(g, gx, width / 2 - lw, inner, width / 2, C.line);
        fillRect(g, gx, -width / 2, inner, -width / 2 + lw, C.line);
      }
      disc(g, gx - side * pitch.penalty_mark_distance, 0, lw, C.line);
      for (const sy of [-1, 1]) {
        const centre = Math.atan2(-sy, -side);
        ring(g, gx, sy * hw, pitch.corner_arc_radius, lw, centre - Math.PI / 4, centre + Math.PI / 4);
      }
      const postX = gx - side * pitch.post_radius;
      const postY = pitch.goal_width / 2 + pitch.post_radius;
      for (const sy of [-1, 1]) disc(g, postX, sy * postY, pitch.post_radius, C.post, C.ink, 0.25 * pitch.post_radius);
    }
    const t = Math.max(0.05, 2 * px);
    fillRect(g, -wl - t, ww, wl + t, ww + t, C.wall);
    fillRect(g, -wl - t, -ww - t, wl + t, -ww, C.wall);
    fillRect(g, -wl - t, -ww, -wl, ww, C.wall);
    fillRect(g, wl, -ww, wl + t, ww, C.wall);
    return layer;
  }

  function tracePolygons(g, polygons, close) {
    g.beginPath();
    for (const poly of polygons) {
      poly.forEach(([x, y], i) => (i === 0 ? g.moveTo(x, y) : g.lineTo(x, y)));
      if (close) g.closePath();
    }
  }

  function robotAt(k, slot) {
    const row = F.robots[k][slot];
    if (!row || row[0] === null || row[1] === null) return null;
    const [team, number] = data.roster[slot];
    return {
      team, number,
      x: mm(row[0]), y: mm(row[1]), angle: row[2] === null ? 0 : row[2] / 1000,
      state: row[3], hasBall: row[4] === 1,
      command: row.slice(5, 10), wheels: row.slice(10, 13), battery: row.length > 13 ? row[13] : null,
    };
  }

  function drawRobot(r) {
    const outlinePx = Math.max(1, 0.02 * scale);
    ctx.save();
    worldTransform(ctx);
    ctx.translate(r.x, r.y);
    ctx.rotate(r.angle);
    ctx.fillStyle = teamColour(r.team);
    tracePolygons(ctx, robotShape.pieces, true);
    ctx.fill();
    ctx.lineJoin = "round";
    ctx.lineWidth = (r.hasBall ? 2 : 1) * outlinePx / scale;
    ctx.strokeStyle = r.hasBall ? C.has_ball : C.ink;
    tracePolygons(ctx, robotShape.loops, false);
    ctx.stroke();
    ctx.fillStyle = C.ink;
    tracePolygons(ctx, [robotShape.marker], true);
    ctx.fill();
    ctx.restore();
    const d = robotShape.labelOffset;
    const [nx, ny] = toDevice(r.x + d * Math.cos(r.angle), r.y + d * Math.sin(r.angle));
    const diameter = 2 * robotShape.extent * scale;
    ctx.fillStyle = C.ink;
    ctx.font = Math.max(8, Math.round(0.45 * diameter)) + "px sans-serif";
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    ctx.fillText(String(r.number), nx, ny);
  }

  function drawState(r) {
    const [cx, cy] = toDevice(r.x, r.y);
    const reach = 0.75 * robotShape.extent * scale;
    ctx.fillStyle = C.label;
    ctx.font = Math.max(9, Math.round(0.8 * robotShape.extent * scale)) + "px sans-serif";
    ctx.textAlign = "left";
    ctx.textBaseline = "bottom";
    ctx.fillText("S" + r.state, cx + reach, cy - reach);
  }

  function render() {
    if (!pitchLayer) return;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(pitchLayer, 0, 0);
    const robots = [];
    for (let slot = 0; slot < data.roster.length; slot++) {
      const r = robotAt(idx, slot);
      if (r) { robots.push(r); drawRobot(r); }
    }
    for (const r of robots) drawState(r);
    const [bx, by] = F.ball[idx];
    if (bx !== null && by !== null) {
      ctx.save();
      worldTransform(ctx);
      disc(ctx, mm(bx), mm(by), ballRadius, C.ball, C.ink, Math.max(1, 0.012 * scale) / scale);
      ctx.restore();
    }
    const chosen = selected === null ? null : robotAt(idx, selected);
    if (chosen) {
      const [cx, cy] = toDevice(chosen.x, chosen.y);
      ctx.beginPath();
      ctx.arc(cx, cy, 1.45 * robotShape.extent * scale, 0, 2 * Math.PI);
      ctx.setLineDash([4, 3]);
      ctx.lineWidth = Math.max(1.5, 0.04 * scale);
      ctx.strokeStyle = C.has_ball;
      ctx.stroke();
      ctx.setLineDash([]);
    }
    renderHud();
    renderDetail();
    renderEvents();
  }

  // -- panels -------------------------------------------------------------------------------
  function renderHud() {
    const score = F.score[idx];
    $("score").textContent = score[0] + " : " + score[1];
    $("clock").textContent = halfName(F.half[idx]) + " " + formatClock(F.clock[idx] / 1000);
    $("mode").textContent = data.strings[F.mode[idx]].replace(/_/g, " ").toUpperCase();
    const call = data.strings[F.call[idx]];
    $("call").textContent = call ? "last: " + call.replace(/_/g, " ") : "";
    $("time").textContent = time.toFixed(1) + " s";
  }

  function row(table, name, value) {
    const tr = document.createElement("tr");
    const th = document.createElement("th");
    const td = document.createElement("td");
    th.textContent = name;
    td.textContent = value;
    tr.append(th, td);
    table.append(tr);
  }

  const fmt = (v, digits) => (v === null || v === undefined ? "–" : Number(v).toFixed(digits));

  function renderDetail() {
    detail.replaceChildren();
    if (selected === null) {
      const p = document.createElement("p");
      p.className = "hint";
      p.textContent = "Click a robot on the pitch.";
      detail.append(p);
      return;
    }
    const [team, number] = data.roster[selected];
    const table = document.createElement("table");
    row(table, "Robot", team + " " + number);
    const r = robotAt(idx, selected);
    if (!r) {
      row(table, "Status", "not on the pitch in this frame");
    } else {
      const c = r.command;
      row(table, "Position", "x " + fmt(r.x, 3) + " m, y " + fmt(r.y, 3) + " m");
      row(table, "Heading", fmt((r.angle * 180) / Math.PI, 1) + "\u00b0");
      row(table, "Motion state", "S" + r.state);
      row(table, "Has ball", r.hasBall ? "yes" : "no");
      row(table, "Command", "state " + fmt(c[0], 0) + ", heading " + fmt(c[1], 1) + "\u00b0, speed "
        + fmt(c[2], 1) + " rpm, handler " + (c[3] ? "on" : "off") + ", kick " + fmt(c[4], 2));
      row(table, "Wheels (rpm)", "A " + fmt(r.wheels[0], 1) + " \u00b7 B " + fmt(r.wheels[1], 1)
        + " \u00b7 C " + fmt(r.wheels[2], 1));
      if (r.battery !== null && r.battery !== undefined) row(table, "Battery", fmt(r.battery, 1) + " %");
    }
    detail.append(table);
  }

  function renderEvents() {
    let past = 0;
    while (past < events.length && events[past].t <= time + 1e-9) past++;
    if (past === pastEvents) return;
    pastEvents = past;
    const items = eventList.children;
    for (let i = 0; i < items.length; i++) {
      items[i].classList.toggle("past", i < past - 1);
      items[i].classList.toggle("current", i === past - 1);
    }
  }

  function buildEvents() {
    for (const { e, t } of events) {
      const li = document.createElement("li");
      li.dataset.t = String(t);
      if (e.team) {
        const swatch = document.createElement("span");
        swatch.className = "swatch";
        swatch.style.background = teamColour(e.team);
        li.append(swatch);
      }
      const parts = [formatClock(t), String(e.kind || "event").replace(/_/g, " ")];
      if (e.team) parts.push(e.team + (e.robot !== null && e.robot !== undefined ? " " + e.robot : ""));
      if (e.detail) parts.push("(" + String(e.detail).replace(/_/g, " ") + ")");
      li.append(document.createTextNode(parts.join("  ")));
      li.title = "t = " + t.toFixed(3) + " s";
      li.addEventListener("click", () => seekTime(t));
      eventList.append(li);
    }
  }

  // -- input --------------------------------------------------------------------------------
  function pick(event) {
    const rect = canvas.getBoundingClientRect();
    const px = ((event.clientX - rect.left) * canvas.width) / rect.width;
    const py = ((event.clientY - rect.top) * canvas.height) / rect.height;
    const x = (px - canvas.width / 2) / scale;
    const y = (canvas.height / 2 - py) / scale;
    let best = null;
    let bestDistance = 1.2 * robotShape.extent;
    for (let slot = 0; slot < data.roster.length; slot++) {
      const r = robotAt(idx, slot);
      if (!r) continue;
      const dist = Math.hypot(r.x - x, r.y - y);
      if (dist <= bestDistance) { best = slot; bestDistance = dist; }
    }
    selected = best;
    render();
  }

  function resize() {
    const dpr = window.devicePixelRatio || 1;
    const cssWidth = Math.max(240, canvas.clientWidth || 800);
    const cssHeight = (cssWidth * viewH) / viewW;
    canvas.style.height = cssHeight + "px";
    canvas.width = Math.round(cssWidth * dpr);
    canvas.height = Math.round(cssHeight * dpr);
    scale = canvas.width / viewW;
    pitchLayer = drawPitchLayer();
    render();
  }

  playButton.addEventListener("click", () => setPlaying(!playing));
  speedSelect.addEventListener("change", () => {
    const v = Number(speedSelect.value);
    speed = SPEEDS.includes(v) ? v : 1;
  });
  timeline.addEventListener("input", () => seekFrame(Number(timeline.value)));
  canvas.addEventListener("click", pick);
  window.addEventListener("resize", resize);
  document.addEventListener("keydown", (event) => {
    const tag = event.target && event.target.tagName;
    if (tag === "BUTTON" || tag === "SELECT" || tag === "INPUT") return;
    if (event.key === " ") { event.preventDefault(); setPlaying(!playing); }
    else if (event.key === "ArrowRight") seekFrame(idx + 1);
    else if (event.key === "ArrowLeft") seekFrame(idx - 1);
  });

  $("title").textContent = data.title;
  timeline.max = String(n - 1);
  buildEvents();
  statsPanel($("stats"), data.stats, teamColour);
  resize();

  window.robosoccerViewer = Object.freeze({
    time: () => time,
    playing: () => playing,
    frameCount: () => n,
    frame: () => idx,
    selected: () => (selected === null ? null : data.roster[selected].join(" ")),
  });
})();
