// The packet inspector's page logic: input, the packet list (virtual: only the visible rows
// exist, so a 10 MB capture stays responsive), the field tree and the hex view with two-way
// highlighting, and the packet builder. The decoding is inspector.js's. SPDX-License-Identifier: MIT OR Apache-2.0
"use strict";

(() => {
  const $ = (id) => document.getElementById(id);
  const ROW = 22;
  const HEX_LIMIT = 4096; // bytes shown for a long run of stray bytes
  const state = { streams: [], rows: [], selected: -1, cache: new Map(), pinned: null, nodes: [] };
  const KIND = { packet: "packet", bad_crc: "bad CRC", bad_length: "bad length", incomplete: "incomplete", stray: "stray bytes" };

  function load(streams) {
    const rows = [];
    streams.forEach((s, i) => Inspector.scan(s.data, i, rows));
    state.streams = streams;
    state.rows = rows;
    state.cache.clear();
    state.selected = -1;
    const count = (k) => rows.filter((r) => r.kind === k).length;
    const bytes = streams.reduce((s, x) => s + x.data.length, 0);
    $("summary").textContent = `${bytes} bytes in ${streams.length} stream${streams.length === 1 ? "" : "s"}: ${count("packet")} packets, ${count("bad_crc")} bad CRC, ${count("bad_length")} bad length, ${count("incomplete")} incomplete, ${rows.filter((r) => r.kind === "stray").reduce((s, r) => s + r.length, 0)} stray bytes`;
    $("list-spacer").style.height = `${rows.length * ROW}px`;
    $("list").scrollTop = 0;
    renderList();
    if (rows.length) select(rows.findIndex((r) => r.kind === "packet") >= 0 ? rows.findIndex((r) => r.kind === "packet") : 0);
    else clearDetail("Nothing found");
  }

  function bytesOf(row) {
    const data = state.streams[row.stream].data;
    return data.subarray(row.offset, row.offset + Math.min(row.length, row.kind === "stray" ? HEX_LIMIT : row.length));
  }

  function decoded(i) {
    let d = state.cache.get(i);
    if (!d) {
      const row = state.rows[i];
      d = row.kind === "stray" ? null : Inspector.decode(bytesOf(row));
      state.cache.set(i, d);
    }
    return d;
  }

  function renderList() {
    const list = $("list");
    const first = Math.max(0, Math.floor(list.scrollTop / ROW) - 5);
    const last = Math.min(state.rows.length, first + Math.ceil(list.clientHeight / ROW) + 10);
    for (const el of [...list.querySelectorAll(".row")]) el.remove();
    const frag = document.createDocumentFragment();
    for (let i = first; i < last; i++) {
      const row = state.rows[i];
      const d = decoded(i);
      const el = document.createElement("div");
      el.className = "row" + (i === state.selected ? " selected" : "");
      el.style.top = `${i * ROW}px`;
      el.dataset.index = String(i);
      el.dataset.kind = row.kind;
      const status = row.kind === "stray" ? `${row.length} stray` : row.kind !== "packet" ? KIND[row.kind] : d.error ? d.error[0] : "ok";
      const cls = row.kind === "stray" ? "st-stray" : status === "ok" ? "st-ok" : "st-bad";
      const cells = [String(i + 1), "0x" + row.offset.toString(16), d?.direction ?? "", d?.version ?? "", d?.command ?? (d && d.order !== null ? `order 0x${d.order.toString(16)}` : state.streams[row.stream].name), status];
      cells.forEach((text, k) => {
        const span = document.createElement("span");
        span.textContent = String(text);
        if (k === 5) span.className = cls;
        el.append(span);
      });
      el.addEventListener("click", () => select(i));
      frag.append(el);
    }
    list.append(frag);
  }

  function clearDetail(text) {
    $("detail-title").textContent = text;
    $("tree").replaceChildren();
    $("hexview").replaceChildren();
  }

  function select(i) {
    state.selected = i;
    state.pinned = null;
    const row = state.rows[i];
    const list = $("list");
    if (i * ROW < list.scrollTop || (i + 1) * ROW > list.scrollTop + list.clientHeight) list.scrollTop = Math.max(0, i * ROW - list.clientHeight / 2);
    renderList();
    const stream = state.streams[row.stream];
    $("detail-title").textContent = `#${i + 1}: ${KIND[row.kind]}, ${row.length} bytes at offset ${row.offset} of ${stream.name}`;
    const bytes = bytesOf(row);
    const d = decoded(i);
    const tree = $("tree");
    tree.replaceChildren();
    state.nodes = [];
    if (d) {
      const banner = document.createElement("div");
      banner.id = "verdict";
      banner.className = "banner" + (d.error ? "" : " ok");
      banner.dataset.error = d.error ? d.error[0] : "";
      banner.textContent = d.error ? `${d.error[0]}: ${d.error[1]}` : "a valid packet";
      tree.append(banner);
      for (const n of d.nodes) addNode(tree, n, 0);
    } else {
      const banner = document.createElement("div");
      banner.className = "banner";
      banner.textContent = `${row.length} bytes the stream parser drops: no packet header, or a rejected candidate's first byte`;
      tree.append(banner);
    }
    renderHex(bytes, d);
  }

  function addNode(parent, n, depth) {
    const el = document.createElement("div");
    el.className = "node" + (n.children.length ? " group" : "") + (n.bad ? " bad" : "");
    el.style.paddingLeft = `${4 + depth * 16}px`;
    el.dataset.offset = String(n.offset);
    el.dataset.size = String(n.size);
    if (n.path) {
      el.dataset.path = n.path;
      el.dataset.value = n.value === null ? "null" : String(n.value);
      el.dataset.type = typeof n.value === "number" ? "int" : "str";
    }
    const span = n.size > 1 ? `${n.offset}-${n.offset + n.size - 1}` : n.size === 1 ? `${n.offset}` : "";
    for (const [cls, text] of [["label", n.label], ["value", n.value === null ? "" : String(n.value)], ["text", [span && `bytes ${span}`, n.text].filter(Boolean).join(" · ")]]) {
      const s = document.createElement("span");
      s.className = cls;
      s.textContent = text;
      el.append(s);
    }
    if (n.doc) el.title = n.doc;
    el.addEventListener("mouseenter", () => highlight(n));
    el.addEventListener("mouseleave", () => highlight(state.pinned));
    el.addEventListener("click", (e) => {
      e.stopPropagation();
      state.pinned = state.pinned === n ? null : n;
      highlight(state.pinned);
    });
    n.el = el;
    state.nodes.push(n);
    parent.append(el);
    for (const c of n.children) addNode(parent, c, depth + 1);
  }

  function renderHex(bytes, d) {
    const view = $("hexview");
    view.replaceChildren();
    const bad = new Set();
    if (d) for (const n of state.nodes) if (n.bad) for (let k = n.offset; k < n.offset + n.size; k++) bad.add(k);
    for (let at = 0; at < bytes.length; at += 16) {
      const line = document.createElement("div");
      line.className = "hexrow";
      const off = document.createElement("span");
      off.className = "off";
      off.textContent = at.toString(16).padStart(4, "0");
      line.append(off);
      for (let k = at; k < Math.min(at + 16, bytes.length); k++) {
        const b = document.createElement("b");
        b.textContent = bytes[k].toString(16).padStart(2, "0");
        b.dataset.i = String(k);
        if (bad.has(k)) b.className = "bad";
        b.addEventListener("mouseenter", () => highlight(deepest(k)));
        b.addEventListener("mouseleave", () => highlight(state.pinned));
        b.addEventListener("click", () => {
          state.pinned = deepest(k);
          highlight(state.pinned);
        });
        line.append(b);
      }
      view.append(line);
    }
  }

  /** The smallest node (the field, or the bit group) that covers byte k. */
  function deepest(k) {
    let best = null;
    for (const n of state.nodes) {
      if (k >= n.offset && k < n.offset + n.size && (!best || n.size < best.size || (n.size === best.size && n.children.length && !best.children.length))) best = n;
    }
    return best;
  }

  function highlight(n) {
    for (const el of document.querySelectorAll(".node.hi, .hexrow b.hi")) el.classList.remove("hi");
    for (const el of document.querySelectorAll(".node.pinned")) el.classList.remove("pinned");
    if (state.pinned?.el) state.pinned.el.classList.add("pinned");
    if (!n) return;
    n.el?.classList.add("hi");
    for (let k = n.offset; k < n.offset + n.size; k++) document.querySelector(`#hexview b[data-i="${k}"]`)?.classList.add("hi");
  }

  function inspectHex() {
    const parsed = Inspector.parseHex($("hex").value);
    if (parsed.error) {
      $("summary").textContent = parsed.error;
      return;
    }
    load([{ name: "pasted hex", data: parsed.data }]);
  }

  async function openFile(file) {
    const buf = new Uint8Array(await file.arrayBuffer());
    const streams = Inspector.streamsOf(buf);
    for (const s of streams) s.name = `${file.name}: ${s.name}`;
    load(streams);
  }

  // ---- the builder ----
  function setupBuilder() {
    const versions = Inspector.SPEC.protocols;
    $("b-version").replaceChildren(...versions.map((p) => new Option(`${p.name} (document V${p.document})`, String(p.version))));
    $("b-version").value = String(versions[versions.length - 1].version);
    const proto = () => Inspector.BY_VERSION.get(Number($("b-version").value)).proto;
    const fillCommands = () => {
      const keep = $("b-command").value;
      $("b-command").replaceChildren(...proto().commands.map((c) => new Option(`0x${c.order.toString(16).padStart(2, "0")} ${c.name}`, c.name)));
      if (proto().commands.some((c) => c.name === keep)) $("b-command").value = keep;
      fillParams();
    };
    const command = () => proto().commands.find((c) => c.name === $("b-command").value);
    const fillParams = () => {
      const box = $("b-params");
      box.replaceChildren();
      for (const p of command().params.filter((q) => q.const === null)) {
        const label = document.createElement("label");
        const [lo, hi] = p.ranges.length ? [Math.min(...p.ranges.map((r) => r[0])), Math.max(...p.ranges.map((r) => r[1]))] : Inspector.LIMITS[p.type];
        let input;
        if (p.enum) {
          input = document.createElement("select");
          for (const [v, name] of Object.entries(proto().enums[p.enum])) input.append(new Option(`${v} ${name}`, v));
        } else {
          input = document.createElement("input");
          input.type = "number";
          input.min = String(lo);
          input.max = String(hi);
          input.value = String(p.ranges.length ? p.ranges.find((r) => r[0] <= 0 && r[1] >= 0) ? 0 : p.ranges[p.ranges.length - 1][0] : p.cameraMask ? 1 : 0);
        }
        input.dataset.param = p.name;
        input.addEventListener("input", update);
        label.title = `${p.type}${p.ranges.length ? ", " + p.ranges.map((r) => `[${r[0]}, ${r[1]}]`).join(" or ") : ""}${p.scale ? `, resolution ${p.scale} ${p.unit}` : ""}. ${p.doc}`;
        label.append(`${p.name} `, input);
        box.append(label);
      }
      update();
    };
    function update() {
      const values = {};
      for (const el of $("b-params").querySelectorAll("[data-param]")) values[el.dataset.param] = Number(el.value);
      try {
        const data = Inspector.build(proto(), command(), values, Number($("b-sub").value));
        $("b-out").textContent = Inspector.toHex(data);
        $("b-error").textContent = "";
      } catch (e) {
        $("b-out").textContent = "";
        $("b-error").textContent = e.message;
      }
    }
    $("b-version").addEventListener("change", fillCommands);
    $("b-command").addEventListener("change", fillParams);
    $("b-sub").addEventListener("change", update);
    $("b-inspect").addEventListener("click", () => {
      if (!$("b-out").textContent) return;
      $("hex").value = $("b-out").textContent;
      inspectHex();
    });
    fillCommands();
  }

  $("inspect").addEventListener("click", inspectHex);
  $("file").addEventListener("change", (e) => {
    if (e.target.files[0]) openFile(e.target.files[0]);
  });
  $("list").addEventListener("scroll", () => requestAnimationFrame(renderList));
  $("list").addEventListener("keydown", (e) => {
    if (e.key === "ArrowDown" && state.selected + 1 < state.rows.length) select(state.selected + 1);
    if (e.key === "ArrowUp" && state.selected > 0) select(state.selected - 1);
  });
  document.addEventListener("dragover", (e) => {
    e.preventDefault();
    document.body.classList.add("dragging");
  });
  document.addEventListener("dragleave", () => document.body.classList.remove("dragging"));
  document.addEventListener("drop", (e) => {
    e.preventDefault();
    document.body.classList.remove("dragging");
    if (e.dataTransfer.files[0]) openFile(e.dataTransfer.files[0]);
  });
  setupBuilder();
  // For tests and the console: the rows found and a way to select one.
  window.inspectorUI = { state, select, load, openFile };
})();
