// phonglab's web page: loads the lab (phonglab.js/.wasm), builds the panel from the scene's
// schema, forwards keys and the pointer as the desktop lab reads them, and draws every frame.
// window.phonglab is the page's interface for scripts and the tests (tests/web).
"use strict";

(() => {
  // Where the page's start goes, in ms from the navigation (scripts/bench-web-three.sh).
  const startMarks = { script: performance.now() };
  const canvas = document.getElementById("canvas");
  const $ = (id) => document.getElementById(id);

  // DOM key codes to GLFW's, which the lab model's key table (src/lab/key_codes.h) speaks.
  function glfwKey(code) {
    let m = /^Key([A-Z])$/.exec(code);
    if (m) return m[1].charCodeAt(0);
    m = /^Digit([0-9])$/.exec(code);
    if (m) return 48 + Number(m[1]);
    m = /^F([0-9]+)$/.exec(code);
    if (m) return 289 + Number(m[1]);
    const named = { Space: 32, Escape: 256, Enter: 257, Tab: 258, Backspace: 259, ArrowRight: 262,
      ArrowLeft: 263, ArrowDown: 264, ArrowUp: 265, ShiftLeft: 340, ControlLeft: 341,
      AltLeft: 342, ShiftRight: 344, ControlRight: 345, AltRight: 346, Equal: 61, Minus: 45,
      BracketLeft: 91, BracketRight: 93, Comma: 44, Period: 46, Slash: 47, Backquote: 96,
      Semicolon: 59, Quote: 39, Backslash: 92 };
    return named[code] ?? -1;
  }

  function start(M) {
    const api = {
      init: M.cwrap("pl_init", "number", ["string"]),
      fatal: M.cwrap("pl_fatal", "string", []),
      errors: () => JSON.parse(M.ccall("pl_errors", "string", [], [])),
      page: () => JSON.parse(M.ccall("pl_page", "string", [], [])),
      schema: () => JSON.parse(M.ccall("pl_schema", "string", [], [])),
      values: () => JSON.parse(M.ccall("pl_values", "string", [], [])),
      keys: () => JSON.parse(M.ccall("pl_keys", "string", [], [])),
      set: M.cwrap("pl_set", "string", ["string", "string"]),
      command: M.cwrap("pl_command", "string", []),
      query: M.cwrap("pl_query", "string", []),
      sceneJson: M.cwrap("pl_scene_json", "string", []),
      loadScene: M.cwrap("pl_load_scene", "string", ["string", "string"]),
      key: M.cwrap("pl_key", "number", ["number", "number"]),
      held: M.cwrap("pl_held", null, ["number", "number"]),
      frame: M.cwrap("pl_frame", "number", ["number", "number", "number", "number", "number"]),
      frameStatusAddress: M.cwrap("pl_frame_status", "number", []),
      allocations: M.cwrap("pl_allocations", "number", []),
      status: () => JSON.parse(M.ccall("pl_status", "string", [], [])),
      split: M.cwrap("pl_split", "string", ["number", "string", "number"]),
      splitDifference: M.cwrap("pl_split_difference", null, ["number", "number"]),
      demo: M.cwrap("pl_demo", "string", ["string"]),
      sections: () => JSON.parse(M.ccall("pl_sections", "string", [], [])),
      pick: M.cwrap("pl_pick", "number", ["number", "number"]),
      pointer: M.cwrap("pl_pointer", "number", ["number", "number", "number"]),
      inspect: () => JSON.parse(M.ccall("pl_inspect", "string", [], [])),
      arrows: () => JSON.parse(M.ccall("pl_arrows", "string", [], [])),
      readPixels: M.cwrap("pl_read_pixels", "number", []),
      sync: M.cwrap("pl_sync", null, []),
      program: M.cwrap("pl_program", "string", ["string", "string"]),
      map: M.cwrap("pl_map", "string", ["string", "number", "number", "number"]),
      exercises: () => JSON.parse(M.ccall("pl_exercises", "string", [], [])),
      starter: (e) => JSON.parse(M.ccall("pl_starter", "string", ["string"], [e])),
      check: (e) => JSON.parse(M.ccall("pl_check", "string", ["string"], [e])),
      lines: (x, y) => JSON.parse(M.ccall("pl_lines", "string", ["number", "number"], [x, y])),
    };

    // The frame status, read in place from the wasm memory each frame (WebLab::FrameStatus in
    // src/web/web_lab.cpp, in its order): no JSON, no allocation.
    const FS = { width: 0, height: 1, flags: 2, splitDivider: 3, time: 4, cpuMs: 5, gpuMs: 6,
      textVersion: 7 };
    const FLAG = { split: 1, inspectTool: 2, sideView: 4, animating: 8, onPath: 16,
      wireframe: 32, fly: 64 };
    let frameStatusView = null;
    function frameStatus() {
      // Made again only when the memory has grown (its buffer is then a new one).
      if (frameStatusView === null || frameStatusView.buffer !== M.HEAPF64.buffer) {
        frameStatusView = new Float64Array(M.HEAPF64.buffer, api.frameStatusAddress(), 8);
      }
      return frameStatusView;
    }

    startMarks.wasm = performance.now();  // phonglab.wasm fetched, compiled and instantiated
    // What the learner had before a reload (the browser's storage): the two shaders, the
    // exercise, whether the program was drawing, and the scene as a query. A URL with a query of
    // its own says its scene; one without takes the stored scene back.
    const STORE = "phonglab.exercise.v1";
    let stored = null;
    try { stored = JSON.parse(localStorage.getItem(STORE) || "null"); } catch (e) { stored = null; }
    const startQuery = location.search || (stored && stored.query ? stored.query : "");
    if (api.init(startQuery) !== 0) {
      $("fatal").hidden = false;
      $("fatal").textContent = "phonglab cannot start: " + api.fatal();
      return;
    }
    startMarks.init = performance.now();  // the scene read, the WebGL context made
    const page = api.page();
    const bare = page["hide-panel"] !== undefined && page["hide-panel"] !== "0";
    if (bare) document.body.classList.add("bare");

    // --- the canvas at the scene's size, in CSS pixels -------------------------------------
    function fitCanvas() {
      const s = api.status();
      canvas.style.width = s.width + "px";
      canvas.style.height = s.height + "px";
    }

    // --- errors: the URL's and the panel's, each naming its parameter ----------------------
    function showErrors() {
      const list = $("errors");
      list.replaceChildren();
      for (const e of api.errors()) {
        const li = document.createElement("li");
        li.dataset.parameter = e.parameter;
        li.textContent = e.parameter + ": " + e.message;
        list.appendChild(li);
      }
    }

    // --- the panel, from the schema --------------------------------------------------------
    const rows = new Map();  // name -> {row, refresh(values)}
    let timeRow = () => {};  // follows exercise 1's clock each frame (the time row's)

    function toHex(text) {
      const c = text.split(",").map(Number);
      if (c.length !== 3 || c.some((v) => !(v >= 0 && v <= 1))) return null;
      return "#" + c.map((v) => Math.round(v * 255).toString(16).padStart(2, "0")).join("");
    }
    function fromHex(hex) {
      const n = parseInt(hex.slice(1), 16);
      const f = (v) => String(Math.round((v / 255) * 1000) / 1000);
      return [f((n >> 16) & 255), f((n >> 8) & 255), f(n & 255)].join(",");
    }

    function setParam(name, value) {
      const message = api.set(name, value);
      const r = rows.get(name);
      if (r) {
        r.row.classList.toggle("bad", message !== "");
        r.message.textContent = message;
      }
      showErrors();
      refresh();
      fitCanvas();
      return message;
    }

    function makeRow(p) {
      const row = document.createElement("div");
      row.className = "row";
      row.dataset.parameter = p.name;
      const label = document.createElement("label");
      label.className = "name";
      label.textContent = p.name;
      label.title = p.help;
      const value = document.createElement("div");
      value.className = "value";
      const message = document.createElement("div");
      message.className = "message";
      row.append(label, value, message);
      let refreshRow = () => {};
      const text = (cls) => {
        const t = document.createElement("input");
        t.type = "text";
        t.className = cls;
        t.name = p.name;
        t.placeholder = p.shape;
        t.title = p.help;
        t.addEventListener("change", () => setParam(p.name, t.value.trim()));
        value.appendChild(t);
        return t;
      };
      if (p.widget === "slider" || p.widget === "log-slider") {
        const log = p.widget === "log-slider";
        const range = document.createElement("input");
        range.type = "range";
        range.title = p.help;
        const lo = p.panelLo, hi = p.panelHi;
        range.min = log ? Math.log(lo) : lo;
        range.max = log ? Math.log(hi) : hi;
        range.step = (range.max - range.min) / 1000;
        const t = text("num");
        range.addEventListener("input", () => {
          const v = log ? Math.exp(Number(range.value)) : Number(range.value);
          t.value = String(Math.round(v * 1000) / 1000);
          setParam(p.name, t.value);
        });
        value.prepend(range);
        // A material term is a strength or a colour of its own (shape "F|R,G,B"): a colour
        // picker beside the slider; the slider is off while the term is a colour.
        let pick = null;
        if (p.shape.includes("R,G,B")) {
          pick = document.createElement("input");
          pick.type = "color";
          pick.title = "the term's own colour (the Materials chapter's)";
          pick.addEventListener("input", () => {
            t.value = fromHex(pick.value);
            setParam(p.name, t.value);
          });
          value.prepend(pick);
        }
        refreshRow = (vals) => {
          t.value = vals[0] ?? "";
          const v = Number(vals[0]);
          range.disabled = !Number.isFinite(v);
          if (Number.isFinite(v)) range.value = log ? Math.log(Math.max(v, lo)) : v;
          if (pick) {
            const hex = toHex(t.value);
            if (hex) pick.value = hex;
          }
        };
      } else if (p.widget === "radio") {
        const inputs = p.choices.map((c) => {
          const l = document.createElement("label");
          const r = document.createElement("input");
          r.type = "radio";
          r.name = p.name;
          r.value = c;
          r.addEventListener("change", () => { if (r.checked) setParam(p.name, c); });
          l.append(r, " " + c);
          value.appendChild(l);
          return r;
        });
        refreshRow = (vals) => { for (const r of inputs) r.checked = vals[0] === r.value; };
      } else if (p.widget === "combo") {
        const s = document.createElement("select");
        s.name = p.name;
        // A choice that is an action (the table's material) shows "(none)" while the value is
        // none of its entries.
        if (p.name === "material") s.add(new Option("(none)", ""));
        for (const c of p.choices) s.add(new Option(c, c));
        s.addEventListener("change", () => { if (s.value !== "") setParam(p.name, s.value); });
        value.appendChild(s);
        refreshRow = (vals) => { s.value = vals[0] ?? ""; };
      } else if (p.widget === "checkbox") {
        const c = document.createElement("input");
        c.type = "checkbox";
        c.name = p.name;
        c.addEventListener("change", () => setParam(p.name, c.checked ? "on" : "off"));
        value.appendChild(c);
        refreshRow = (vals) => { c.checked = vals[0] === "on" || vals[0] === "true"; };
      } else if (p.widget === "color") {
        const c = document.createElement("input");
        c.type = "color";
        const t = text("vec");
        c.addEventListener("input", () => { t.value = fromHex(c.value); setParam(p.name, t.value); });
        value.prepend(c);
        refreshRow = (vals) => {
          t.value = vals[0] ?? "";
          const hex = toHex(t.value);
          c.disabled = hex === null;  // over-bright colours are typed
          if (hex) c.value = hex;
        };
      } else if (p.widget === "lights") {
        const a = document.createElement("textarea");
        a.name = p.name;
        a.title = p.help + "\nOne light a line.";
        a.addEventListener("change", () => setParam(p.name, a.value.trim()));
        value.appendChild(a);
        // Each line's light as Multiple lights' program names it (dirLight, pointLights[0]...).
        const names = document.createElement("div");
        names.className = "light-names";
        value.appendChild(names);
        refreshRow = (vals) => {
          a.value = vals.join("\n");
          a.rows = Math.max(2, vals.length);
          names.textContent = (api.status().light_names || [])
            .map((n, i) => "line " + (i + 1) + ": " + n).join(" · ");
        };
      } else if (p.name === "time") {
        // Exercise 1's clock as the desktop lab has it: play/pause (P) and a slider over one lap
        // (4 pi seconds), beside the value ("none": the light stays where it is).
        const play = document.createElement("button");
        play.type = "button";
        play.className = "play";
        play.textContent = "play";
        play.title = "play or pause the light on exercise 1's path (P)";
        play.addEventListener("click", () => { api.key(80, 0); refresh(); timeRow(frameStatus()); });
        const range = document.createElement("input");
        range.type = "range";
        range.min = 0;
        range.max = 12.566;
        range.step = 0.01;
        range.title = p.help;
        const t = text("num");
        range.addEventListener("input", () => { t.value = range.value; setParam(p.name, range.value); });
        value.prepend(play, range);
        refreshRow = (vals) => {
          t.value = vals[0] ?? "";
          const v = Number(vals[0]);
          if (Number.isFinite(v)) range.value = v % 12.566;
        };
        // Each frame, from the frame status: written only when it changes.
        let shownTime = NaN;
        timeRow = (fs) => {
          const label = fs[FS.flags] & FLAG.animating ? "pause" : "play";
          if (play.textContent !== label) play.textContent = label;
          const time = fs[FS.time];
          if (fs[FS.flags] & FLAG.onPath && document.activeElement !== t && time !== shownTime) {
            shownTime = time;
            t.value = String(Math.round(time * 1000) / 1000);
            range.value = time % 12.566;
          }
        };
      } else if (p.name.endsWith("-map")) {
        // A lighting map: its source typed (builtin:crate, none), or an image file opened here,
        // decoded by the browser and handed to phonglab under the file's name.
        const t = text("map");
        const open = document.createElement("input");
        open.type = "file";
        open.accept = "image/png,image/jpeg";
        open.title = "open a PNG or JPEG file as the map";
        open.addEventListener("change", async () => {
          const file = open.files[0];
          if (!file) return;
          const message = await openMap(file);
          if (message !== "") {
            row.classList.add("bad");
            row.querySelector(".message").textContent = message;
          } else {
            setParam(p.name, file.name);
          }
          open.value = "";
        });
        value.appendChild(open);
        refreshRow = (vals) => { t.value = vals[0] ?? ""; };
      } else if (p.shape === "") {
        return null;  // --no-light-cube, --no-fit: the switches say the same
      } else {
        const t = text(p.shape.includes(",") ? "vec" : "num");
        refreshRow = (vals) => { t.value = vals[0] ?? ""; };
      }
      rows.set(p.name, { row, message, refresh: refreshRow });
      return row;
    }

    // An image file as a lighting map: the browser decodes it, its RGBA rows go to phonglab
    // under the file's name. "" when taken, else why not.
    async function openMap(file) {
      let bitmap;
      try {
        bitmap = await createImageBitmap(file, { colorSpaceConversion: "none",
          premultiplyAlpha: "none" });
      } catch (err) {
        return file.name + ": not an image the browser can read (a PNG or JPEG file)";
      }
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const ctx = canvas.getContext("2d");
      ctx.drawImage(bitmap, 0, 0);
      const rgba = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
      const ptr = M._malloc(rgba.length);
      if (ptr === 0) return file.name + ": out of memory for its pixels";
      M.HEAPU8.set(rgba, ptr);
      const message = api.map(file.name, bitmap.width, bitmap.height, ptr);
      M._free(ptr);
      return message;
    }

    // The schema, read once: its values are read again after each change (api.values()).
    const SCHEMA = api.schema();
    function buildPanel() {
      const form = $("controls");
      form.addEventListener("submit", (e) => e.preventDefault());
      const sections = new Map();
      for (const p of SCHEMA) {
        const row = makeRow(p);
        if (!row) continue;
        if (!sections.has(p.section)) sections.set(p.section, []);
        sections.get(p.section).push(row);
      }
      // In the lab model's order, as the window's panel (the inspect and exercise sections are
      // the page's own boxes above, the stats its status line).
      for (const s of api.sections()) {
        if (s.name === "split") {
          form.appendChild(splitControls(s.title));
          continue;
        }
        if (!sections.has(s.name)) continue;
        const h = document.createElement("h2");
        h.textContent = s.title;
        h.dataset.section = s.name;
        form.appendChild(h);
        for (const r of sections.get(s.name)) form.appendChild(r);
      }
      const table = $("key-table");
      for (const k of api.keys()) {
        const tr = table.insertRow();
        tr.insertCell().textContent = k.keys;
        tr.insertCell().textContent = k.action;
      }
    }

    // The split view (B): left of the divider the scene, right of it another shorthand.
    let splitRefresh = () => {};
    function splitControls(title) {
      const box = document.createElement("div");
      const h = document.createElement("h2");
      h.textContent = title;
      h.dataset.section = "split";
      // A row of the panel's: its name on the left, its controls in `value`.
      const controlRow = (parameter, name) => {
        const row = document.createElement("div");
        row.className = "row";
        row.dataset.parameter = parameter;
        const label = document.createElement("label");
        label.className = "name";
        label.textContent = name;
        const value = document.createElement("div");
        value.className = "value";
        row.append(label, value);
        return { row, value };
      };
      const { row, value } = controlRow("split", "right side");
      const on = document.createElement("input");
      on.type = "checkbox";
      const pick = document.createElement("select");
      for (const name of ["phong", "gouraud", "blinn", "flat", "custom"]) pick.add(new Option(name, name));
      const apply = () => { api.split(on.checked ? 1 : 0, pick.value, api.status().split_divider); };
      on.addEventListener("change", apply);
      pick.addEventListener("change", apply);
      value.append(on, pick, " drag the divider on the view");
      // As the desktop's: the right half as the heat map of the two halves' difference.
      const { row: diffRow, value: diffValue } = controlRow("split-difference", "difference");
      const diff = document.createElement("input");
      diff.type = "checkbox";
      diff.title = "the right half shows |left - right| as a heat map";
      const amplify = document.createElement("input");
      amplify.type = "range";
      amplify.min = "1";
      amplify.max = "32";
      amplify.step = "1";
      amplify.title = "amplify the difference";
      const shown = document.createElement("span");
      const applyDiff = () => {
        api.splitDifference(diff.checked ? 1 : 0, Number(amplify.value));
        shown.textContent = " amplify " + amplify.value + "x";
      };
      diff.addEventListener("change", applyDiff);
      amplify.addEventListener("input", applyDiff);
      diffValue.append(diff, amplify, shown);
      box.append(h, row, diffRow);
      splitRefresh = (s) => {
        on.checked = s.split;
        if (s.split_shading) pick.value = s.split_shading;
        diff.checked = s.split_difference;
        amplify.value = String(s.split_amplify);
        shown.textContent = " amplify " + s.split_amplify + "x";
      };
      return box;
    }

    // The inspected point's pixel ledger: the CPU reference's figures beside the GL shader's.
    let lastLedger = {};
    function showLedger() {
      const r = api.inspect();
      lastLedger = r;
      const table = $("ledger");
      table.replaceChildren();
      const s = api.status();
      $("inspect-tool").classList.toggle("on", s.inspect_tool);
      $("inspect-tool").textContent = s.inspect_tool ? "click the view (I: off)" : "pick a point";
      // The side view, as the lab's inspect section offers it: once a point is inspected.
      $("side-view").hidden = r.cpu === undefined && !s.side_view;
      $("side-view").textContent = s.side_view ? "back to your view (O)" : "side view of the arrows (O)";
      if (r.error) { $("inspect-where").textContent = r.error; return; }
      if (r.cpu === undefined) { $("inspect-where").textContent = ""; return; }
      // The figures as the lab's panel prints them: four decimals, the difference in two digits.
      $("inspect-where").textContent = "pixel " + r.x + "," + r.y + ": GL vs CPU figures differ by " +
        r.max_difference.toPrecision(2) + " at most";
      const fmt = (v) => Array.isArray(v) ? v.map((x) => x.toFixed(4)).join(" ") : v.toFixed(4);
      const head = table.insertRow();
      for (const t of ["figure", "CPU reference", "GL shader"]) {
        const th = document.createElement("th");
        th.textContent = t;
        head.appendChild(th);
      }
      const row = (name, a, b) => {
        const tr = table.insertRow();
        tr.insertCell().textContent = name;
        tr.insertCell().textContent = fmt(a);
        tr.insertCell().textContent = fmt(b);
      };
      for (const k of ["position", "N", "colour"]) row(k, r.cpu[k], r.gl[k]);
      r.cpu.lights.forEach((l, i) => {
        // In the lab panel's order (the page's JSON keeps it): N.L, R.V, N.H, then L, V, R, H.
        for (const k of Object.keys(l)) row("light " + i + " " + k, l[k], r.gl.lights[i][k]);
      });
      // The lighting maps: the uv, the level of detail and each map's texel.
      if (r.cpu.maps) {
        for (const k of Object.keys(r.cpu.maps)) row("maps " + k, r.cpu.maps[k], r.gl.maps[k]);
      }
    }
    $("inspect-tool").addEventListener("click", (e) => {
      e.preventDefault();
      api.key(73, 0);  // I, as on the desktop
      showLedger();
    });
    // O (the key or the button): the camera turned to the arrows' side, or back; the note says
    // which, as the lab's does.
    const sideViewDone = () => { $("inspect-note").textContent = api.status().note; };
    $("side-view").addEventListener("click", (e) => {
      e.preventDefault();
      api.key(79, 0);
      sideViewDone();
      refresh();
    });

    function refresh() {
      splitRefresh(api.status());
      showLedger();
      // The values alone: the schema's names, help and ranges do not change.
      const values = api.values();
      for (let i = 0; i < SCHEMA.length; ++i) {
        const r = rows.get(SCHEMA[i].name);
        if (r && document.activeElement?.closest?.(".row") !== r.row) r.refresh(values[i]);
      }
    }

    // --- actions ---------------------------------------------------------------------------
    function download(name, blob) {
      const a = document.createElement("a");
      a.href = URL.createObjectURL(blob);
      a.download = name;
      document.body.appendChild(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(a.href), 1000);
    }
    function stamp() {
      return new Date().toISOString().replace(/[-:]/g, "").replace("T", "-").slice(0, 15);
    }
    function screenshot() {
      drawNow();
      canvas.toBlob((b) => download("phonglab-" + stamp() + ".png", b), "image/png");
    }
    async function copyText(text) {
      $("command").textContent = text;
      try {
        await navigator.clipboard.writeText(text);
        $("command").textContent = text + "\n(copied)";
      } catch (e) {
        // No clipboard permission (a file:// page, an old browser): select it to copy by hand.
        const range = document.createRange();
        range.selectNodeContents($("command"));
        getSelection().removeAllRanges();
        getSelection().addRange(range);
      }
    }
    const copyCommand = () => copyText(api.command());
    const copyLink = () => copyText(location.origin + location.pathname + "?" + api.query());
    const saveScene = () =>
      download("phonglab-scene.json", new Blob([api.sceneJson()], { type: "application/json" }));
    $("screenshot").addEventListener("click", screenshot);
    $("copy-command").addEventListener("click", copyCommand);
    $("copy-link").addEventListener("click", copyLink);
    // The note's demo (G or N changed nothing here): the scene where the switch shows.
    $("note-demo").addEventListener("click", () => {
      api.demo(texts.note_demo);
      refresh();
      fitCanvas();
    });
    $("save-scene").addEventListener("click", saveScene);
    $("open-scene").addEventListener("change", async (e) => {
      const file = e.target.files[0];
      if (!file) return;
      const message = api.loadScene(await file.text(), file.name);
      $("command").textContent = message === "" ? "opened " + file.name : message;
      refresh();
      fitCanvas();
      e.target.value = "";
    });

    // --- input: held keys and the pointer, read every frame ---------------------------------
    // The keys held go to phonglab as they go down and up: its table (lab/key_codes.h, the
    // window's GLFW codes) says which fly the camera.
    let lookDx = 0, lookDy = 0, scroll = 0, buttons = 0;
    const typing = () => document.activeElement?.closest?.("#panel") != null;
    document.addEventListener("keydown", (e) => {
      if (typing()) return;
      const k = glfwKey(e.code);
      if (k < 0) return;
      api.held(k, 1);
      if (e.repeat) return;
      const mods = (e.shiftKey ? 1 : 0) | (e.ctrlKey ? 2 : 0) | (e.altKey ? 4 : 0);
      const r = api.key(k, mods);
      if (r & 1) e.preventDefault();
      if (r & 2) screenshot();
      if (r & 4) copyCommand();
      if (r & 8) saveScene();
      if (r & 16) sideViewDone();
      refresh();
      fitCanvas();
    });
    document.addEventListener("keyup", (e) => {
      const k = glfwKey(e.code);
      if (k >= 0) api.held(k, 0);
    });
    window.addEventListener("blur", () => api.held(-1, 0));
    canvas.addEventListener("contextmenu", (e) => e.preventDefault());
    // The left button goes to the lab model's pointer as the window's does (a click picks on
    // its release, a press moved past 4 pixels is a drag that orbits, one on the divider moves
    // it); the buttons go with each frame, and phonglab says whether they turn the camera.
    let leftDown = false;
    canvas.addEventListener("pointerdown", (e) => {
      canvas.focus();
      if (e.button === 0) {
        leftDown = true;
        api.pointer(0, e.offsetX, e.offsetY);
      }
      buttons = e.buttons;
      canvas.setPointerCapture(e.pointerId);
    });
    canvas.addEventListener("pointerup", (e) => {
      buttons = e.buttons;
      if (e.button !== 0 || !leftDown) return;
      leftDown = false;
      const picked = api.pointer(2, e.offsetX, e.offsetY);
      if (picked !== 0) showLedger();
      // Your program line by line at the point just picked (after the page has painted).
      if (picked === 1 && programDrawing) {
        $("exercise-lines-head").textContent = "following your program at the point…";
        setTimeout(showLines, 20);
      }
    });
    canvas.addEventListener("pointermove", (e) => {
      buttons = e.buttons;
      if (leftDown) api.pointer(1, e.offsetX, e.offsetY);
      if (buttons) { lookDx += e.movementX; lookDy += e.movementY; }
    });
    canvas.addEventListener("wheel", (e) => {
      e.preventDefault();
      scroll += e.deltaY < 0 ? 1 : -1;
    }, { passive: false });

    // --- the frame loop ----------------------------------------------------------------------
    let last = null;  // the first frame's time stamp: rAF's may precede performance.now()
    const frameMs = new Float64Array(60);  // the last 60 frames' times, a ring
    const sortedMs = new Float64Array(60);
    let framesTimed = 0;
    let lastStatus = 0;
    // The pointer's buttons go as they are: phonglab knows whether they look (flying: the right
    // one) or turn (orbiting: the left one, unless the inspect tool picks).
    function drawFrame(dt) {
      const failed = api.frame(dt, buttons, lookDx, lookDy, scroll);
      lookDx = lookDy = scroll = 0;
      return failed;
    }
    function drawNow() { drawFrame(0); }
    // The inspected point's arrows over the canvas, as the desktop lab draws them over its view:
    // 3 pixels wide, each letter just past its tip on a dark box (WebGL's lines are 1 pixel).
    const arrowLayer = $("arrows");
    const arrowPen = arrowLayer.getContext("2d");
    let arrowsShown = false;
    function drawArrows(fs) {
      const w = fs[FS.width], h = fs[FS.height];
      if (arrowLayer.width !== w || arrowLayer.height !== h) {
        arrowLayer.width = w;
        arrowLayer.height = h;
        arrowLayer.style.width = w + "px";
        arrowLayer.style.height = h + "px";
      }
      if (lastLedger.cpu === undefined) {
        if (arrowsShown) arrowPen.clearRect(0, 0, w, h);
        arrowsShown = false;
        return;
      }
      const g = arrowPen;
      g.clearRect(0, 0, w, h);
      arrowsShown = true;
      g.lineWidth = 3;
      g.font = "bold 12px sans-serif";
      g.textAlign = "center";
      g.textBaseline = "middle";
      for (const a of api.arrows()) {
        g.strokeStyle = a.colour;
        g.beginPath();
        g.moveTo(a.from[0], a.from[1]);
        g.lineTo(a.tip[0], a.tip[1]);
        g.stroke();
        g.fillStyle = "rgba(0, 0, 0, 0.67)";
        g.fillRect(a.at[0] - 7, a.at[1] - 8, 14, 16);
        g.fillStyle = a.colour;
        g.fillText(a.label, a.at[0], a.at[1]);
      }
    }
    // What the status line says in words (the shading, the camera, the renderer, an error):
    // read again only when the frame status says they may have changed.
    let texts = null, textVersion = -1, statusText = "", noteText = "", noteDemo = "";
    const divider = $("divider");
    let dividerShown = "";
    // One frame of the page: drawn, then what follows it on the page, each written only when
    // it changes. A steady frame asks phonglab for no JSON (tests/web: no allocation).
    function frameStep(now) {
      const dt = last === null ? 0 : Math.min(0.25, (now - last) / 1000);
      if (last !== null) frameMs[framesTimed++ % 60] = now - last;
      last = now;
      drawFrame(dt);
      let fs = frameStatus();
      if (fs[FS.textVersion] !== textVersion) {
        textVersion = fs[FS.textVersion];
        texts = api.status();
        lastStatus = 0;
        fs = frameStatus();  // the call may have grown the memory (a new buffer)
      }
      timeRow(fs);
      drawArrows(fs);
      const split = (fs[FS.flags] & FLAG.split) !== 0;
      const left = fs[FS.splitDivider] * fs[FS.width], height = fs[FS.height];
      if (divider.hidden === split) divider.hidden = !split;
      if (split && dividerShown !== left + " " + height) {
        dividerShown = left + " " + height;
        divider.style.left = left + "px";
        divider.style.height = height + "px";
      }
      if (now - lastStatus > 500) {
        lastStatus = now;
        if (lastLedger.cpu !== undefined) {
          showLedger();  // the point's pixel follows the camera
          fs = frameStatus();
        }
        const n = Math.min(framesTimed, 60);
        sortedMs.set(frameMs);
        const times = sortedMs.subarray(0, n).sort();
        const median = n < 2 ? null : times[n >> 1];
        const gpu = fs[FS.gpuMs];
        const text =
          fs[FS.width] + "x" + fs[FS.height] + "  " + texts.shading + "  camera: " +
          texts.camera_mode + "\n" + "frame " + (median === null ? "…" : median.toFixed(1) + " ms") +
          " (median of the last 60), draw call " + fs[FS.cpuMs].toFixed(1) + " ms" +
          (gpu >= 0 ? ", GPU " + gpu.toFixed(2) + " ms" : "") + "\n" + texts.renderer +
          (texts.error ? "\n" + texts.error : "") + (texts.refused ? "\n" + texts.refused : "");
        if (text !== statusText) {
          statusText = text;
          $("status").textContent = text;
        }
        // The lab model's notes, as the window's panel says them: what a switch changed (and
        // the demo that shows it), why a map or a mesh is not drawn.
        const note = [texts.note, texts.map_error, texts.mesh_error].filter((t) => t).join("\n");
        if (note !== noteText || texts.note_demo !== noteDemo) {
          noteText = note;
          noteDemo = texts.note_demo;
          $("note").hidden = note === "";
          $("note-text").textContent = note;
          $("note-demo").hidden = noteDemo === "";
          $("note-demo").textContent = "open the demo " + noteDemo;
        }
      }
    }
    function loop(now) {
      frameStep(now);
      requestAnimationFrame(loop);
    }

    // --- the Exercise section: your own chapter code, built, drawn and checked ----------------
    const editors = {
      vertex: { text: $("vertex-source"), gutter: $("vertex-gutter"), file: "mine.vert" },
      fragment: { text: $("fragment-source"), gutter: $("fragment-gutter"), file: "mine.frag" },
    };
    let errorLines = { vertex: new Set(), fragment: new Set() };
    // The check's first wrong line (diagnosis.line), marked until the next build or check.
    let wrongLine = { vertex: 0, fragment: 0 };
    function numberLines(which) {
      const e = editors[which];
      const n = e.text.value.split("\n").length;
      const lines = [];
      for (let i = 1; i <= n; ++i) {
        lines.push(errorLines[which].has(i) ? '<span class="error">' + i + "</span>"
          : wrongLine[which] === i ? '<span class="wrong" title="the first wrong line">' + i + "</span>"
          : String(i));
      }
      e.gutter.innerHTML = lines.join("\n");
      e.text.rows = n + 1;
    }
    // "vertex shader:12:5: ..." marks line 12 of the vertex editor.
    function markErrors(message) {
      errorLines = { vertex: new Set(), fragment: new Set() };
      wrongLine = { vertex: 0, fragment: 0 };
      for (const m of message.matchAll(/^(vertex|fragment) shader:(\d+):/gm)) {
        errorLines[m[1]].add(Number(m[2]));
      }
      numberLines("vertex");
      numberLines("fragment");
    }
    function runProgram() {
      const message = api.program(editors.vertex.text.value, editors.fragment.text.value);
      const failed = message !== "" && !/^warning: /.test(message);
      if (!failed) programDrawing = editors.vertex.text.value !== "" || editors.fragment.text.value !== "";
      lastLines = null;
      showLinesHead();
      $("exercise-build").textContent = failed ? message : (message || "built: your program draws");
      $("exercise-build").classList.toggle("ok", !failed);
      markErrors(failed ? message : "");
      drawNow();
      store();
      return message;
    }
    // "(0.412, -0.55, 0.73)": a value of the line analysis, 3 significant digits.
    function vectorText(v) {
      const t = v.map((x) => String(Number(x.toPrecision(3))));
      return t.length === 1 ? t[0] : "(" + t.join(", ") + ")";
    }
    function showVerdict(r) {
      const out = $("exercise-verdict");
      out.replaceChildren();
      const table = $("exercise-scenes");
      table.replaceChildren();
      if (r.error) { out.textContent = r.error; return; }
      const head = document.createElement("span");
      head.className = r.passed ? "passed" : "failed";
      head.textContent = r.passed ? "PASSED" : "FAILED";
      let text = "  " + r.verdict + "\nyour constants: " + r.constants;
      const line = r.diagnosis && r.diagnosis.line;
      wrongLine = { vertex: 0, fragment: 0 };
      if (line) {
        // "vertex shader" or "fragment shader": the editor whose gutter marks it.
        wrongLine[line.file.startsWith("vertex") ? "vertex" : "fragment"] = line.line;
        const said = line.file + ":" + line.line + ": `" + line.code + "`" +
          (line.variable ? ": " + line.variable + " is " + vectorText(line.yours) +
            (line.expected.length ? ", expected " + vectorText(line.expected) : "") : "") +
          ": yours is " + line.relation;
        text += "\nfirst wrong line: " + said;
      }
      numberLines("vertex");
      numberLines("fragment");
      if (r.diagnosis) text += "\ndiagnosis: " + r.diagnosis.message;
      if (r.pixel) text += "\n" + r.pixel;
      for (const h of r.hints) text += "\nhint: " + h;
      out.append(head, text);
      for (const v of r.scenes) {
        const tr = table.insertRow();
        tr.className = v.passed ? "" : "fail";
        tr.insertCell().textContent = v.passed ? "pass" : "FAIL";
        tr.insertCell().textContent = v.name;
        tr.insertCell().textContent = v.max + "/255, mean " + v.mean.toFixed(2);
      }
    }
    // Your program line by line at the inspected point (pl_lines: explain's table), made when a
    // point is picked or on asking, not each frame: it draws dozens of probes.
    let programDrawing = false;
    let lastLines = null;
    function showLinesHead(text) {
      $("exercise-lines").replaceChildren();
      $("exercise-lines-head").textContent = text !== undefined ? text : !programDrawing ? ""
        : "your program line by line: pick a point on the object (Inspect) to see every variable there";
    }
    function showLines() {
      if (!programDrawing) { showLinesHead(); return null; }
      if (!lastLedger || lastLedger.x === undefined) { showLinesHead(); return null; }
      const r = api.lines(lastLedger.x, lastLedger.y);
      lastLines = r;
      if (r.error) { showLinesHead(r.error); return r; }
      if (r.variables_unavailable) {
        showLinesHead("your program line by line: " + r.variables_unavailable);
        return r;
      }
      const first = r.first_wrong_line;
      showLinesHead("your program line by line at pixel " + r.x + "," + r.y + " (matched over " +
        r.matched_over + " pixels): " + (first ? "the first wrong line is " + first.line + " of the " +
          first.file : r.images_pass ? "your image is the reference's: no line is wrong"
          : "no line is wrong: where your image differs, your strengths or shininess are not the scene's") +
        (r.corners_missing ? " (" + r.corners_missing + ")" : "") +
        (r.trace_truncated ? " (" + r.trace_truncated + ")" : ""));
      wrongLine = { vertex: 0, fragment: 0 };
      if (first) wrongLine[first.file.startsWith("vertex") ? "vertex" : "fragment"] = first.line;
      numberLines("vertex");
      numberLines("fragment");
      // As the desktop lab's inspect lists it, for a narrow panel: each line's code once, then
      // each of its values, yours beside what it should be, and the vertex stage's corners.
      const table = $("exercise-lines");
      const right = (v) => v.status === "right" || v.status === "constant" || v.status === "logic";
      const add = (className, where, text) => {
        const tr = table.insertRow();
        tr.className = className;
        tr.insertCell().textContent = where;
        tr.insertCell().textContent = text;
        return tr;
      };
      let shown = "", codeRow = null;
      for (const v of r.variables) {
        const where = (v.stage.startsWith("vertex") ? "vs " : "fs ") + v.line;
        if (where !== shown) {
          codeRow = add("code", where, v.code);
          shown = where;
        }
        const cls = v.first_wrong ? "first" : v.follows_from ? "follows" : right(v) ? "right" : "wrong";
        if (v.first_wrong) codeRow.classList.add("first-code");
        let text = v.variable + (v.occurrence > 1 ? " #" + v.occurrence : "") + " = " + vectorText(v.yours);
        if (!right(v) && v.expected.length) text += ", expected " + vectorText(v.expected);
        text += ": " + v.relation + (v.first_wrong ? " (the first wrong line)"
          : v.follows_from ? " (follows from line " + v.follows_from + ")" : "");
        add(cls + (v.part ? " part" : ""), "", text);
        // The vertex stage at the triangle's three corners, before the interpolation.
        if (v.corners.length) {
          const list = (k) => v.corners.map((x) => x[k].length ? vectorText(x[k]) : "not reached").join(", ");
          let c = "at the corners " + list("yours");
          if (!right(v) && v.corners.some((x) => x.expected.length)) c += "; expected " + list("expected");
          add("corners", "", c);
        }
      }
      return r;
    }
    function checkProgram() {
      const message = runProgram();
      if (message !== "" && !/^warning: /.test(message)) {
        showVerdict({ error: "your program does not build: see the message above" });
        return null;
      }
      const r = api.check($("exercise-name").value);
      showVerdict(r);
      drawNow();
      return r;
    }
    function loadStarter() {
      const s = api.starter($("exercise-name").value);
      editors.vertex.text.value = s.vertex;
      editors.fragment.text.value = s.fragment;
      markErrors("");
      store();
    }
    // The command line's exercises, from the wasm: the list cannot drift from `check`'s.
    for (const e of api.exercises()) {
      const o = new Option(e.name, e.name);
      o.title = e.meaning;
      $("exercise-name").add(o);
    }
    $("exercise-name").value = "specular";
    // Kept at every keystroke, so that a reload never loses typed code; "Starter" is the way
    // back to the exercise's starters.
    function store() {
      try {
        localStorage.setItem(STORE, JSON.stringify({
          exercise: $("exercise-name").value, vertex: editors.vertex.text.value,
          fragment: editors.fragment.text.value, drawing: programDrawing, query: api.query() }));
      } catch (e) { /* storage full or off: nothing kept */ }
    }
    $("exercise-name").addEventListener("change", store);
    addEventListener("pagehide", store);
    setInterval(store, 2000);  // the scene as the panel changes it
    for (const which of ["vertex", "fragment"]) {
      const t = editors[which].text;
      t.addEventListener("input", () => { numberLines(which); store(); });
      // Keys typed here are the editor's, never the camera's or the lab's.
      t.addEventListener("keydown", (e) => {
        e.stopPropagation();
        if (e.key === "Enter" && (e.ctrlKey || e.metaKey)) { e.preventDefault(); runProgram(); }
        if (e.key === "Tab") {
          e.preventDefault();
          t.setRangeText("    ", t.selectionStart, t.selectionEnd, "end");
          numberLines(which);
        }
      });
      t.addEventListener("keyup", (e) => e.stopPropagation());
    }
    $("exercise-starter").addEventListener("click", loadStarter);
    $("exercise-run").addEventListener("click", runProgram);
    $("exercise-check").addEventListener("click", () => {
      $("exercise-verdict").textContent = "checking…";
      // Let the page paint "checking" before the check holds the thread.
      setTimeout(checkProgram, 20);
    });
    $("exercise-stop").addEventListener("click", () => {
      api.program("", "");
      programDrawing = false;
      lastLines = null;
      showLinesHead();
      $("exercise-build").textContent = "phonglab's own shading";
      $("exercise-build").classList.add("ok");
      drawNow();
      store();
    });
    $("exercise-open").addEventListener("change", async (e) => {
      for (const f of e.target.files) {
        const which = /\.vert$/i.test(f.name) ? "vertex" : /\.frag$/i.test(f.name) ? "fragment" : null;
        if (!which) continue;
        editors[which].text.value = await f.text();
        editors[which].file = f.name;
        numberLines(which);
      }
      e.target.value = "";
    });
    $("exercise-save").addEventListener("click", () => {
      for (const which of ["vertex", "fragment"]) {
        const a = document.createElement("a");
        a.href = URL.createObjectURL(new Blob([editors[which].text.value], { type: "text/plain" }));
        a.download = editors[which].file;
        a.click();
        URL.revokeObjectURL(a.href);
      }
    });
    // What was typed before the reload, else the exercise's starters.
    if (stored && typeof stored.vertex === "string" && typeof stored.fragment === "string") {
      if ([...$("exercise-name").options].some((o) => o.value === stored.exercise)) {
        $("exercise-name").value = stored.exercise;
      }
      editors.vertex.text.value = stored.vertex;
      editors.fragment.text.value = stored.fragment;
      numberLines("vertex");
      numberLines("fragment");
      if (stored.drawing) runProgram();
    } else {
      loadStarter();
    }

    buildPanel();
    refresh();
    showErrors();
    fitCanvas();
    startMarks.panel = performance.now();  // the panel built
    drawNow();
    api.sync();
    const firstFrameMs = performance.now();  // navigation start to the first frame drawn
    startMarks.frame = firstFrameMs;  // its programs built, drawn and finished
    requestAnimationFrame(loop);
    if ("serviceWorker" in navigator && location.protocol.startsWith("http")) {
      navigator.serviceWorker.register("sw.js").catch(() => {});
    }

    // For scripts and the tests: the same calls the panel makes.
    window.phonglab = {
      ready: true,
      firstFrameMs,
      startMarks,
      errors: () => api.errors(),
      set: (name, value) => setParam(name, value),
      key: (k, mods = 0) => api.key(k, mods),
      split: (on, shorthand = "", divider = 0.5) => api.split(on ? 1 : 0, shorthand, divider),
      splitDifference: (on, amplify = 4) => api.splitDifference(on ? 1 : 0, amplify),
      demo: (name) => { const r = api.demo(name); refresh(); fitCanvas(); return r; },
      inspect: () => api.inspect(),
      arrows: () => api.arrows(),  // the inspected point's arrows on the canvas
      // The inspect tool's click at canvas pixel (x, y): 1 when an object is there.
      pick: (x, y) => { const r = api.pick(x, y); showLedger(); if (r === 1) showLines(); return r; },
      // Your program line by line at the inspected point, as the table under the editors shows
      // it (explain --json's variables, first_wrong_line, ...): made anew when asked.
      lines: () => showLines(),
      command: () => api.command(),
      query: () => api.query(),
      status: () => api.status(),
      sceneJson: () => api.sceneJson(),
      // The Exercise section: your two shaders' texts into the editors and built ("" or the
      // compiler's message), then checked against an exercise (check --json's object).
      program(vertex, fragment) {
        editors.vertex.text.value = vertex;
        editors.fragment.text.value = fragment;
        return runProgram();
      },
      check(exercise) {
        $("exercise-name").value = exercise;
        return checkProgram();
      },
      starter: (exercise) => api.starter(exercise),
      loadScene: (text, name = "scene.json") => api.loadScene(text, name),
      // A map from an image's bytes (a PNG or JPEG file's), as the map rows' file button
      // takes one: "" when taken, else why not.
      openMap: (bytes, name) => openMap(new File([bytes], name)),
      // The median and 95th percentile of `n` frames' times in ms, each frame waited for (a
      // one-pixel read makes the browser finish it): scripts/bench-web.sh.
      timeFrames(n = 200) {
        const times = [];
        for (let i = 0; i < n + 10; ++i) {
          const t0 = performance.now();
          drawFrame(1 / 60);
          api.sync();
          if (i >= 10) times.push(performance.now() - t0);  // the first frames build programs
        }
        times.sort((a, b) => a - b);
        return { median: times[Math.floor(n / 2)], p95: times[Math.floor(n * 0.95)],
          renderer: api.status().renderer };
      },
      // The C++ allocations of `n` of the page's frames (each as its frame loop runs one), after
      // 10 to settle: a steady frame makes none (tests/web).
      steadyAllocations(n = 100) {
        let t = performance.now();
        for (let i = 0; i < 10; ++i) frameStep(t += 16);
        const before = api.allocations();
        for (let i = 0; i < n; ++i) frameStep(t += 16);
        return api.allocations() - before;
      },
      allocations: () => api.allocations(),
      // Where a frame's time goes (scripts/bench-web-three.sh prints it): the mean of `n`
      // frames' parts, each one call of drawFrame's, and of the whole drawFrame, in ms.
      profileFrames(n = 200) {
        const parts = { status: [], frame: [], sync: [], whole: [] };
        for (let i = 0; i < n + 10; ++i) {
          const t0 = performance.now();
          api.status();
          const t1 = performance.now();
          api.frame(1 / 60, 0, 0, 0, 0);  // drawFrame's call, no input
          const t2 = performance.now();
          api.sync();
          const t3 = performance.now();
          drawFrame(1 / 60);
          api.sync();
          const t4 = performance.now();
          if (i < 10) continue;
          parts.status.push(t1 - t0);
          parts.frame.push(t2 - t1);
          parts.sync.push(t3 - t2);
          parts.whole.push(t4 - t3);
        }
        // Means: a browser's clock counts in 0.1 ms steps, finer than a part's median can say.
        const out = {};
        for (const [k, v] of Object.entries(parts)) out[k] = v.reduce((a, b) => a + b, 0) / n;
        return out;
      },
      // Draws a frame (no time passes) and returns the canvas's pixels, RGBA rows top first,
      // as base64.
      pixelsBase64() {
        if (drawFrame(0) !== 0) throw new Error(api.fatal());
        const s = api.status();
        const p = api.readPixels();
        const bytes = M.HEAPU8.subarray(p, p + s.width * s.height * 4);
        let text = "";
        for (let i = 0; i < bytes.length; i += 0x8000) {
          text += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
        }
        return btoa(text);
      },
    };
  }

  // Opened as a file, the browser will not let the page fetch its WebAssembly: say so at the
  // top, with the way to serve it, instead of a TypeError below the fold.
  const SERVE = "serve this folder and open it over http: `make web-serve` in phonglab's source, " +
    "or `python3 -m http.server` here, then http://127.0.0.1:8000/";
  createPhonglab({ canvas }).then(start, (e) => {
    $("fatal").hidden = false;
    $("fatal").textContent = location.protocol === "file:"
      ? "phonglab cannot start from a file:// page: " + SERVE
      : "phonglab cannot start: " + e;
  });
})();
