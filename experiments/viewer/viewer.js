// The m2m replay viewer (issue 13). Reads the replay embedded in the page (format v1,
// docs/REPLAY_FORMAT.md; the writer and the checking reader are lib/replay/replay_format.cpp) and
// plays it on a canvas.
//
// Loading walks the file once: it notes where each frame's move codes and events start, keeps the
// keyframes (every robot's cell every K frames), a copy of the inventory at each keyframe, the
// per-frame counts (tasks done, items stored, planner failures) and each robot's goal changes.
// Showing frame t then starts from keyframe floor(t / K) and applies at most K - 1 frames of
// 4-bit move codes, so scrubbing to any tick costs the same at tick 10 and at tick 28,800.
//
// URL: #t=TICK opens at a tick, #robot=N selects a robot (its goal drawn), #play=1 starts playing,
// #speed=S sets the speed (ticks per second, 1 to 1000), e.g. #t=100&robot=3&play=1&speed=100.
// In test mode the shown tick is also written into the element with id m2m-played.
// Test hook: window.m2mViewer = {ready, frames, robots, seek(t), tick(), robotCells(t),
// robotPhases(t), itemsAt(t), layout(), colors}. With #test=1 in the URL the page writes the
// shown tick, the layout and the colors as JSON into the element with id m2m-test; with #bench=N
// it draws N frames and writes its frame times into the one with id m2m-bench. Script errors go
// into the one with id m2m-errors (the browser test reads all three with chromium --dump-dom).
"use strict";
(function () {
  const errorSink = document.getElementById("m2m-errors");
  const errors = [];
  function reportError(message) {
    errors.push(String(message));
    errorSink.textContent = errors.join("\n");
  }
  window.addEventListener("error", (e) => reportError("error: " + e.message + " at line " + e.lineno));
  window.addEventListener("unhandledrejection", (e) => reportError("unhandled rejection: " + e.reason));
  const consoleError = console.error.bind(console);
  console.error = function (...args) {
    reportError("console.error: " + args.join(" "));
    consoleError(...args);
  };

  // ---- Colours (RGB; the browser test compares pixels with these) ----
  const COLORS = {
    free: [244, 244, 241],
    obstacle: [59, 63, 69],
    storage: [217, 199, 163],
    station: [76, 110, 245],
    home: [200, 230, 201],
    idle: [134, 142, 150],
    to_pickup: [247, 140, 0],
    carrying: [201, 42, 42],
  };
  const PHASES = ["idle", "to_pickup", "carrying"];
  const PHASE_NAMES = ["idle", "to pickup", "carrying"];
  function hslToRgb(h, s, l) {
    const k = (n) => (n + h / 30) % 12;
    const a = s * Math.min(l, 1 - l);
    const f = (n) => l - a * Math.max(-1, Math.min(k(n) - 3, Math.min(9 - k(n), 1)));
    return [Math.round(255 * f(0)), Math.round(255 * f(8)), Math.round(255 * f(4))];
  }
  const css = (rgb) => "rgb(" + rgb[0] + "," + rgb[1] + "," + rgb[2] + ")";

  // ---- Decoding ----
  // Fields of each event type: bit 0 robot, 1 task, 2 cell, 3 cell2, 4 sku, 5 value.
  const EVENT_FIELDS = [0, 54, 15, 2, 7, 23, 55, 32, 32, 32];
  const EV = { Release: 1, Assign: 2, Unassign: 3, Commit: 4, Pick: 5, Drop: 6, Failure: 7,
               Fallback: 8, Exchange: 9 };
  const EVENT_INTS = 7; // type, robot, task, cell, cell2, sku, value

  function base64Bytes(text) {
    const bin = atob(text.trim());
    const out = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) out[i] = bin.charCodeAt(i);
    return out;
  }

  function parse(bytes) {
    let p = 0;
    const fail = (what) => { throw new Error("replay byte " + p + ": " + what); };
    const varint = () => {
      let v = 0, mul = 1, b;
      do {
        if (p >= bytes.length) fail("truncated");
        b = bytes[p++];
        v += (b & 127) * mul;
        mul *= 128;
      } while (b & 128);
      return v;
    };
    const u32 = () => {
      const v = (bytes[p] | (bytes[p + 1] << 8) | (bytes[p + 2] << 16) | (bytes[p + 3] << 24)) >>> 0;
      p += 4;
      return v;
    };
    if (String.fromCharCode(...bytes.subarray(0, 8)) !== "M2MRPLAY") fail("not an m2m replay");
    p = 8;
    const version = u32();
    if (version !== 1) fail("format version " + version + ", this page reads version 1");
    const R = {};
    R.height = varint();
    R.width = varint();
    const n = R.height * R.width;
    R.kinds = bytes.slice(p, p + n);
    p += n;
    R.robots = varint();
    R.skus = varint();
    R.K = varint();
    R.window = varint();
    const metaLen = varint();
    R.meta = JSON.parse(new TextDecoder().decode(bytes.subarray(p, p + metaLen)));
    p += metaLen;
    R.homes = new Int32Array(R.robots);
    for (let i = 0; i < R.robots; ++i) R.homes[i] = varint() - 1;
    const items = new Int16Array(n).fill(-1);
    const itemCount = varint();
    for (let i = 0; i < itemCount; ++i) {
      const c = varint();
      items[c] = varint();
    }
    p += 4; // header checksum (m2m replay checked it)
    R.storageCells = 0;
    R.itemCells = [];
    for (let c = 0; c < n; ++c) {
      const k = R.kinds[c];
      if (k === 101) ++R.storageCells; // 'e'
      if (k === 101 || k === 115) R.itemCells.push(c); // 'e', 's'
    }
    let stored = 0;
    for (const c of R.itemCells) if (items[c] >= 0 && R.kinds[c] === 101) ++stored;

    const moveAt = [], eventFirst = [], done = [], storedAt = [], fails = [];
    const keyCells = [], keyItems = [];
    let eventBuf = new Int32Array(1 << 16), eventCount = 0;
    const goalFrames = [], goalTask = [], goalCell = [];
    for (let i = 0; i < R.robots; ++i) { goalFrames.push([0]); goalTask.push([-1]); goalCell.push([-1]); }
    let completed = 0, failures = 0;
    const packed = (R.robots + 1) >> 1;
    // Segments of K frames (stored, not deflated: `m2m replay` writes the page so), each starting
    // with a keyframe.
    for (let f = 0; ; ) {
      const marker = bytes[p++];
      if (marker === 69) break; // 'E'
      if (marker !== 83) fail("expected a segment"); // 'S'
      varint(); // first frame
      const count = varint(), method = bytes[p++];
      varint(); // raw size
      const end = varint() + p;
      if (method !== 0) fail("a deflated segment: make the page with m2m replay");
      for (let k = 0; k < count; ++k, ++f) {
        if (bytes[p++] !== 70) fail("expected a frame"); // 'F'
        moveAt.push(p);
        p += packed;
        const events = varint();
        eventFirst.push(eventCount);
        for (let e = 0; e < events; ++e) {
          if ((eventCount + 1) * EVENT_INTS > eventBuf.length) {
            const bigger = new Int32Array(eventBuf.length * 2);
            bigger.set(eventBuf);
            eventBuf = bigger;
          }
          const o = eventCount * EVENT_INTS;
          const type = bytes[p++];
          eventBuf[o] = type;
          const mask = EVENT_FIELDS[type];
          for (let j = 0; j < 6; ++j) eventBuf[o + 1 + j] = (mask >> j) & 1 ? varint() - 1 : -1;
          ++eventCount;
          const cell = eventBuf[o + 3], sku = eventBuf[o + 5];
          if (type === EV.Release && cell >= 0) items[cell] = sku;
          else if (type === EV.Pick) {
            if (R.kinds[cell] === 101) --stored;
            items[cell] = -1;
          } else if (type === EV.Drop) {
            ++completed;
            if (eventBuf[o + 6] === 0) { items[cell] = sku; if (R.kinds[cell] === 101) ++stored; }
          } else if (type === EV.Commit) {
            const r = eventBuf[o + 1];
            goalFrames[r].push(f); goalTask[r].push(eventBuf[o + 2]); goalCell[r].push(cell);
          } else if (type === EV.Failure) failures += eventBuf[o + 6];
        }
        done.push(completed);
        storedAt.push(stored);
        fails.push(failures);
        if (k === 0) {
          const cells = new Int32Array(R.robots);
          for (let i = 0; i < R.robots; ++i) cells[i] = varint();
          keyCells.push(cells);
          keyItems.push(items.slice());
        }
      }
      if (p !== end) fail("a segment's frames end at byte " + p + ", not " + end);
      p = end + 4; // its checksum (m2m replay checked it)
    }
    eventFirst.push(eventCount);
    R.frames = moveAt.length;
    R.moveAt = Uint32Array.from(moveAt);
    R.eventFirst = Uint32Array.from(eventFirst);
    R.events = eventBuf;
    R.done = Int32Array.from(done);
    R.stored = Int32Array.from(storedAt);
    R.fails = Int32Array.from(fails);
    R.keyCells = keyCells;
    R.keyItems = keyItems;
    R.goalFrames = goalFrames.map((a) => Int32Array.from(a));
    R.goalTask = goalTask.map((a) => Int32Array.from(a));
    R.goalCell = goalCell.map((a) => Int32Array.from(a));
    R.bytes = bytes;
    return R;
  }

  // ---- The state at a frame ----
  function robotCellsAt(R, t, out) {
    const base = Math.floor(t / R.K);
    out.set(R.keyCells[base]);
    const W = R.width, bytes = R.bytes;
    const delta = [0, -W, 1, W, -1];
    for (let f = base * R.K + 1; f <= t; ++f) {
      const at = R.moveAt[f];
      for (let i = 0; i < R.robots; ++i) {
        const code = (bytes[at + (i >> 1)] >> ((i & 1) << 2)) & 15;
        out[i] += delta[code % 5];
      }
    }
    return out;
  }
  function robotPhasesAt(R, t, out) {
    const at = R.moveAt[t], bytes = R.bytes;
    for (let i = 0; i < R.robots; ++i) out[i] = (((bytes[at + (i >> 1)] >> ((i & 1) << 2)) & 15) / 5) | 0;
    return out;
  }
  function itemsAt(R, t, out) {
    const base = Math.floor(t / R.K);
    out.set(R.keyItems[base]);
    const ev = R.events;
    for (let e = R.eventFirst[base * R.K + 1] ?? R.eventFirst[R.frames]; e < R.eventFirst[t + 1]; ++e) {
      const o = e * EVENT_INTS, type = ev[o], cell = ev[o + 3];
      if (type === EV.Release && cell >= 0) out[cell] = ev[o + 5];
      else if (type === EV.Pick) out[cell] = -1;
      else if (type === EV.Drop && ev[o + 6] === 0) out[cell] = ev[o + 5];
    }
    return out;
  }
  function goalAt(R, robot, t) {
    const frames = R.goalFrames[robot];
    let lo = 0, hi = frames.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (frames[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return { task: R.goalTask[robot][lo], cell: R.goalCell[robot][lo] };
  }

  // ---- The page ----
  const loadStart = performance.now();
  let R;
  try {
    R = parse(base64Bytes(document.getElementById("m2m-data").textContent));
  } catch (e) {
    reportError(e.message);
    document.getElementById("meta").textContent = "cannot read the replay: " + e.message;
    return;
  }
  const SKU_COLORS = [];
  for (let k = 0; k < Math.max(1, R.skus); ++k) SKU_COLORS.push(hslToRgb((k * 137.508) % 360, 0.55, 0.5));
  const SKU_CSS = SKU_COLORS.map(css);

  const stage = document.getElementById("stage");
  const canvas = document.getElementById("map");
  const ctx = canvas.getContext("2d");
  const tip = document.getElementById("tip");
  const scrub = document.getElementById("scrub");
  const playButton = document.getElementById("play");
  const speedSelect = document.getElementById("speed");
  const stats = document.getElementById("stats");
  const selectedBox = document.getElementById("selected");

  const cells = new Int32Array(R.robots);
  const phases = new Uint8Array(R.robots);
  const items = new Int16Array(R.height * R.width);
  const occupant = new Int32Array(R.height * R.width).fill(-1);
  let tick = 0, playing = false, speed = 10, carry = 0, lastTime = 0;
  let scale = 1, ox = 0, oy = 0, hovered = -1, pinned = -1;
  const testMode = /[#&]test=1/.test(location.hash);

  // The map's roles, one pixel per cell, drawn scaled up without smoothing.
  const background = document.createElement("canvas");
  background.width = R.width;
  background.height = R.height;
  {
    const g = background.getContext("2d");
    const img = g.createImageData(R.width, R.height);
    const role = { 64: COLORS.obstacle, 101: COLORS.storage, 115: COLORS.station, 114: COLORS.home, 46: COLORS.free };
    for (let c = 0; c < R.width * R.height; ++c) {
      const rgb = role[R.kinds[c]] || COLORS.free;
      img.data.set([rgb[0], rgb[1], rgb[2], 255], 4 * c);
    }
    g.putImageData(img, 0, 0);
  }

  const m = R.meta;
  document.getElementById("meta").textContent =
    m.kind === "one-shot"
      ? "one-shot plan: " + m.map + ", " + m.planner + ", " + R.robots + " robots"
      : [m.map, "density " + m.density, R.robots + " robots", m.method, m.planner, "seed " + m.seed].join(" · ");
  for (const s of [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000]) {
    const o = document.createElement("option");
    o.value = s;
    o.textContent = s + "x";
    if (s === speed) o.selected = true;
    speedSelect.appendChild(o);
  }
  scrub.max = R.frames - 1;
  {
    const legend = document.getElementById("legend");
    const entries = [["idle", COLORS.idle], ["to pickup", COLORS.to_pickup], ["carrying", COLORS.carrying],
                     ["station", COLORS.station], ["storage", COLORS.storage], ["home", COLORS.home]];
    legend.innerHTML = entries.map(([name, rgb]) => '<span class="sw" style="background:' + css(rgb) + '"></span>' + name).join(" ");
  }

  function resize() {
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.max(1, Math.round(stage.clientWidth * dpr));
    canvas.height = Math.max(1, Math.round(stage.clientHeight * dpr));
    canvas.style.width = stage.clientWidth + "px";
    canvas.style.height = stage.clientHeight + "px";
  }
  function fit() {
    const w = stage.clientWidth, h = stage.clientHeight;
    scale = Math.min(w / R.width, h / R.height) * 0.98;
    if (scale >= 3) scale = Math.floor(scale);
    ox = Math.round((w - R.width * scale) / 2);
    oy = Math.round((h - R.height * scale) / 2);
    // #test=1: the map at the top, so that a screenshot and a DOM dump agree on where the cells
    // are although headless Chromium gives them viewports of different heights.
    if (testMode) oy = ox;
  }

  function cellX(c) { return ox + ((c % R.width) + 0.5) * scale; }
  function cellY(c) { return oy + (Math.floor(c / R.width) + 0.5) * scale; }

  function draw() {
    robotCellsAt(R, tick, cells);
    robotPhasesAt(R, tick, phases);
    itemsAt(R, tick, items);
    const dpr = window.devicePixelRatio || 1;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(background, ox, oy, R.width * scale, R.height * scale);
    // Items: a square inside the cell, in the SKU's colour.
    const inset = scale * 0.2, side = scale * 0.6;
    for (const c of R.itemCells) {
      const sku = items[c];
      if (sku < 0) continue;
      ctx.fillStyle = SKU_CSS[sku % SKU_CSS.length];
      ctx.fillRect(ox + (c % R.width) * scale + inset, oy + Math.floor(c / R.width) * scale + inset, side, side);
    }
    // Robots, one path per phase.
    occupant.fill(-1);
    for (let i = 0; i < R.robots; ++i) occupant[cells[i]] = i;
    const radius = scale * 0.4;
    const round = scale >= 4;
    ctx.lineWidth = Math.max(0.5, scale * 0.06);
    ctx.strokeStyle = "rgba(0,0,0,0.55)";
    for (let ph = 0; ph < 3; ++ph) {
      ctx.beginPath();
      for (let i = 0; i < R.robots; ++i) {
        if (phases[i] !== ph) continue;
        const x = cellX(cells[i]), y = cellY(cells[i]);
        if (round) {
          ctx.moveTo(x + radius, y);
          ctx.arc(x, y, radius, 0, 2 * Math.PI);
        } else {
          ctx.rect(x - radius, y - radius, 2 * radius, 2 * radius);
        }
      }
      ctx.fillStyle = css(COLORS[PHASES[ph]]);
      ctx.fill();
      if (round) ctx.stroke();
    }
    const shown = pinned >= 0 ? pinned : hovered;
    if (shown >= 0) drawGoal(shown);
    updatePanel(shown);
  }

  function drawGoal(i) {
    const g = goalAt(R, i, tick);
    const x = cellX(cells[i]), y = cellY(cells[i]);
    ctx.lineWidth = Math.max(1.5, scale * 0.12);
    ctx.strokeStyle = "#111";
    ctx.beginPath();
    ctx.arc(x, y, scale * 0.55, 0, 2 * Math.PI);
    ctx.stroke();
    if (g.cell < 0) return;
    const gx = cellX(g.cell), gy = cellY(g.cell);
    ctx.setLineDash([scale * 0.4, scale * 0.3]);
    ctx.beginPath();
    ctx.moveTo(x, y);
    ctx.lineTo(gx, gy);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.strokeRect(gx - scale * 0.5, gy - scale * 0.5, scale, scale);
  }

  function rc(c) { return c < 0 ? "-" : "(" + Math.floor(c / R.width) + "," + (c % R.width) + ")"; }
  function robotText(i) {
    const g = goalAt(R, i, tick);
    return "robot " + i + "  " + PHASE_NAMES[phases[i]] + "\ncell " + rc(cells[i]) +
      (g.task >= 0 ? "\ntask " + g.task : "") + "\ngoal " + rc(g.cell) +
      (R.homes[i] >= 0 ? "\nhome " + rc(R.homes[i]) : "");
  }

  function windowThroughput(w) {
    const a = Math.min(w * R.window, R.frames - 1), b = Math.min((w + 1) * R.window, R.frames - 1);
    return b > a ? ((R.done[b] - R.done[a]) * 60) / (b - a) : 0;
  }

  function updatePanel(shown) {
    let counts = [0, 0, 0];
    for (let i = 0; i < R.robots; ++i) ++counts[phases[i]];
    const fill = R.storageCells ? (100 * R.stored[tick]) / R.storageCells : 0;
    const hms = new Date(tick * 1000).toISOString().substr(11, 8);
    const rows = [
      ["tick", tick + " / " + (R.frames - 1)],
      ["simulated time", hms],
      ["tasks done", R.done[tick]],
      ["throughput (all)", tick > 0 ? ((R.done[tick] * 60) / tick).toFixed(2) + " /min" : "-"],
      ["storage fill", fill.toFixed(1) + " %"],
      ["planner failures", R.fails[tick]],
      ["idle / to pickup / carrying", counts.join(" / ")],
    ];
    stats.innerHTML = rows.map(([k, v]) => "<tr><td>" + k + "</td><td>" + v + "</td></tr>").join("");
    selectedBox.textContent = shown >= 0 ? robotText(shown) : "Hover a robot for its goal; click to keep it selected.";
    scrub.value = tick;
    drawPlots(fill);
  }

  let plotCache = null;
  function drawPlots() {
    const plot = document.getElementById("plot"), pg = plot.getContext("2d");
    const windows = Math.max(1, Math.ceil((R.frames - 1) / R.window));
    if (!plotCache) {
      const tp = [];
      for (let w = 0; w < windows; ++w) tp.push(windowThroughput(w));
      plotCache = { tp, max: Math.max(1, ...tp) };
    }
    const W = plot.width, H = plot.height, now = tick / Math.max(1, R.frames - 1);
    pg.clearRect(0, 0, W, H);
    const bw = W / windows;
    for (let w = 0; w < windows; ++w) {
      const h = ((H - 14) * plotCache.tp[w]) / plotCache.max;
      pg.fillStyle = (w + 1) * R.window <= tick ? "#4263eb" : "#c5d0f5";
      pg.fillRect(w * bw + 0.5, H - h, Math.max(1, bw - 1), h);
    }
    pg.fillStyle = "#333";
    pg.fillText("max " + plotCache.max.toFixed(1), 2, 10);
    pg.fillStyle = "#e03131";
    pg.fillRect(now * W - 0.5, 0, 1, H);
    const fillCanvas = document.getElementById("fill"), fg = fillCanvas.getContext("2d");
    const FW = fillCanvas.width, FH = fillCanvas.height;
    fg.clearRect(0, 0, FW, FH);
    fg.strokeStyle = "#2b8a3e";
    fg.beginPath();
    const step = Math.max(1, Math.floor(R.frames / FW));
    for (let f = 0; f < R.frames; f += step) {
      const pct = R.storageCells ? R.stored[f] / R.storageCells : 0;
      const x = (f / Math.max(1, R.frames - 1)) * FW, y = FH - pct * (FH - 4) - 2;
      if (f === 0) fg.moveTo(x, y); else fg.lineTo(x, y);
    }
    fg.stroke();
    fg.fillStyle = "#e03131";
    fg.fillRect(now * FW - 0.5, 0, 1, FH);
  }

  const playedSink = document.getElementById("m2m-played");
  function seek(t) {
    tick = Math.max(0, Math.min(R.frames - 1, Math.floor(Number(t) || 0)));
    draw();
    if (testMode) playedSink.textContent = String(tick);
  }
  function setPlaying(on) {
    playing = on && tick < R.frames - 1;
    playButton.innerHTML = playing ? "&#10073;&#10073; Pause" : "&#9654; Play";
    if (playing) {
      lastTime = performance.now();
      carry = 0;
      requestAnimationFrame(loop);
    } else {
      history.replaceState(null, "", "#t=" + tick);
    }
  }
  function loop(now) {
    if (!playing) return;
    // A frame's timestamp can precede the performance.now() taken when playing started.
    carry += (Math.max(0, now - lastTime) / 1000) * speed;
    lastTime = now;
    const steps = Math.floor(carry);
    if (steps > 0) {
      carry -= steps;
      seek(tick + steps);
      if (tick >= R.frames - 1) { setPlaying(false); return; }
    }
    requestAnimationFrame(loop);
  }

  playButton.onclick = () => setPlaying(!playing);
  document.getElementById("back").onclick = () => { setPlaying(false); seek(tick - 1); };
  document.getElementById("fwd").onclick = () => { setPlaying(false); seek(tick + 1); };
  document.getElementById("fit").onclick = () => { fit(); draw(); };
  speedSelect.onchange = () => { speed = Number(speedSelect.value); };
  scrub.oninput = () => seek(scrub.value);
  scrub.onchange = () => history.replaceState(null, "", "#t=" + tick);
  window.addEventListener("keydown", (e) => {
    if (e.target.tagName === "SELECT") return;
    if (e.key === " ") { e.preventDefault(); setPlaying(!playing); }
    else if (e.key === "ArrowRight") { setPlaying(false); seek(tick + (e.shiftKey ? R.K : 1)); }
    else if (e.key === "ArrowLeft") { setPlaying(false); seek(tick - (e.shiftKey ? R.K : 1)); }
    else if (e.key === "f") { fit(); draw(); }
  });

  // Pan (drag), zoom (wheel, about the pointer), hover and click.
  let drag = null;
  function cellAt(e) {
    const r = canvas.getBoundingClientRect();
    const col = Math.floor((e.clientX - r.left - ox) / scale), row = Math.floor((e.clientY - r.top - oy) / scale);
    return col < 0 || row < 0 || col >= R.width || row >= R.height ? -1 : row * R.width + col;
  }
  stage.addEventListener("mousedown", (e) => {
    drag = { x: e.clientX, y: e.clientY, ox, oy, moved: false };
    stage.classList.add("dragging");
  });
  window.addEventListener("mouseup", (e) => {
    stage.classList.remove("dragging");
    if (drag && !drag.moved && e.target === canvas) {
      const c = cellAt(e);
      pinned = c >= 0 ? occupant[c] : -1;
      draw();
    }
    drag = null;
  });
  stage.addEventListener("mousemove", (e) => {
    if (drag) {
      const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
      if (Math.abs(dx) + Math.abs(dy) > 3) drag.moved = true;
      if (drag.moved) { ox = drag.ox + dx; oy = drag.oy + dy; draw(); }
      return;
    }
    const c = cellAt(e);
    const robot = c >= 0 ? occupant[c] : -1;
    if (robot !== hovered) { hovered = robot; draw(); }
    if (robot >= 0) {
      const r = stage.getBoundingClientRect();
      tip.hidden = false;
      tip.textContent = robotText(robot);
      tip.style.left = e.clientX - r.left + 14 + "px";
      tip.style.top = e.clientY - r.top + 14 + "px";
    } else {
      tip.hidden = true;
    }
  });
  stage.addEventListener("mouseleave", () => { tip.hidden = true; if (hovered >= 0) { hovered = -1; draw(); } });
  stage.addEventListener("wheel", (e) => {
    e.preventDefault();
    const r = canvas.getBoundingClientRect();
    const mx = e.clientX - r.left, my = e.clientY - r.top;
    const factor = Math.exp(-e.deltaY * 0.0015);
    const next = Math.max(0.5, Math.min(200, scale * factor));
    ox = mx - ((mx - ox) * next) / scale;
    oy = my - ((my - oy) * next) / scale;
    scale = next;
    draw();
  }, { passive: false });
  window.addEventListener("resize", () => { resize(); fit(); draw(); });

  function hashParams() {
    const out = {};
    for (const part of location.hash.replace(/^#/, "").split("&")) {
      const [k, v] = part.split("=");
      if (k) out[k] = v;
    }
    return out;
  }
  window.addEventListener("hashchange", () => {
    const h = hashParams();
    if (h.t !== undefined && Number(h.t) !== tick) seek(h.t);
  });

  window.m2mViewer = {
    ready: false,
    frames: R.frames,
    robots: R.robots,
    colors: Object.assign({ sku: SKU_COLORS }, COLORS),
    seek,
    tick: () => tick,
    robotCells: (t) => Array.from(robotCellsAt(R, t, new Int32Array(R.robots))),
    robotPhases: (t) => Array.from(robotPhasesAt(R, t, new Uint8Array(R.robots))).map((p) => PHASES[p]),
    itemsAt: (t) => Array.from(itemsAt(R, t, new Int16Array(R.height * R.width))),
    layout: () => {
      const r = canvas.getBoundingClientRect();
      return { left: r.left + ox, top: r.top + oy, scale, width: R.width, height: R.height };
    },
  };

  resize();
  fit();
  const start = hashParams();
  if (start.robot !== undefined) pinned = Math.max(-1, Math.min(R.robots - 1, Number(start.robot) | 0));
  seek(start.t || 0);
  const loadMs = performance.now() - loadStart;
  window.m2mViewer.ready = true;
  if (start.speed) {
    speed = Math.max(1, Math.min(1000, Number(start.speed) || 10));
    speedSelect.value = String(speed);
  }
  if (start.play === "1") setPlaying(true);

  if (start.bench) {
    // Frame time: N frames of consecutive ticks, each ended by a 1-pixel read-back so that the
    // canvas is really rasterised inside the measured time.
    const n = Math.max(1, Number(start.bench) | 0), times = [];
    const from = tick;
    for (let k = 0; k < n; ++k) {
      const t0 = performance.now();
      tick = (from + k) % R.frames;
      draw();
      ctx.getImageData(0, 0, 1, 1);
      times.push(performance.now() - t0);
    }
    times.sort((a, b) => a - b);
    const mean = times.reduce((a, b) => a + b, 0) / n;
    document.getElementById("m2m-bench").textContent = JSON.stringify({
      frames: n, robots: R.robots, load_ms: loadMs, mean_ms: mean, median_ms: times[n >> 1],
      p95_ms: times[Math.min(n - 1, Math.floor(n * 0.95))], max_ms: times[n - 1],
    });
    seek(from);
  }
  if (start.test) {
    document.getElementById("m2m-test").textContent = JSON.stringify({
      tick, layout: window.m2mViewer.layout(), colors: window.m2mViewer.colors,
      robots: window.m2mViewer.robotCells(tick), phases: window.m2mViewer.robotPhases(tick),
      frames: R.frames,
    });
  }
})();
