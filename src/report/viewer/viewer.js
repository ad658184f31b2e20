// guardspeed's viewer: draws the plan embedded in this page (schema guardspeed-viewer/1), with
// pan and zoom, details on click, a scale bar and the simulation's playback. No network.
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('plan-data').textContent);
  const NS = 'http://www.w3.org/2000/svg';
  const svg = document.getElementById('plan');
  const $ = (id) => document.getElementById(id);

  function el(name, attrs, parent) {
    const e = document.createElementNS(NS, name);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  const pts = (ring) => ring.map((p) => p[0] + ',' + -p[1]).join(' ');
  const num = (v) => (Math.abs(v) >= 1e6 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(4) : +v.toPrecision(6)).toString();
  const xy = (p) => '(' + num(p[0]) + ', ' + num(p[1]) + ')';
  const hue = (k) => (k * 137.508) % 360;
  const units = data.units || 'units';

  // ---- bounds
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const p of data.outer) {
    x0 = Math.min(x0, p[0]); x1 = Math.max(x1, p[0]);
    y0 = Math.min(y0, -p[1]); y1 = Math.max(y1, -p[1]);
  }
  const span = Math.max(x1 - x0, y1 - y0) || 1;

  // ---- header
  const cover = data.cover || null;
  const mobileGuards = data.guards.filter((g) => g.kind === 'mobile').length;
  $('title').textContent = data.title;
  let summary;
  if (cover) {
    const patrols = (cover.patrols || []).length;
    const mixed = cover.mobile_cells.length + patrols > 0;
    summary = (mixed ? 'mixed plan: ' + cover.guards.length + ' static + ' + cover.mobile_cells.length + ' mobile guards' +
                       (patrols ? ' + ' + patrols + ' patrols' : '')
                     : 'static cover: ' + cover.guards.length + ' guards that share what they see') +
      '; static guards needed \u2265 ' + cover.lower_bound + '; V_g*/V_e = ' + data.speed_text +
      ' (rounded up); ' + (data.proved ? 'proved' : 'NOT proved');
  } else {
    summary = data.guards_total + ' guards (' + (data.guards.length - mobileGuards) + ' static, ' + mobileGuards +
      ' mobile) in ' + data.cells.length + ' cells; V_g*/V_e = ' + data.speed_text + ', V_g* = ' +
      data.guard_speed_text + ' at V_e = ' + data.evader_speed + ' (rounded up); ' + (data.proved ? 'proved' : 'NOT proved');
  }
  $('summary').textContent = 'n = ' + data.n + (data.holes_count ? ' in ' + (data.holes_count + 1) + ' rings' : '') +
    ' \u00b7 ' + summary + (data.note ? ' \u00b7 ' + data.note : '');

  // ---- layers
  const layerList = [];
  function layer(id, label, visible) {
    const g = el('g', { id: 'layer-' + id }, svg);
    if (label) layerList.push({ id: id, label: label, g: g, visible: visible });
    if (!visible) g.style.display = 'none';
    return g;
  }
  const showCells = cover ? new Set(cover.mobile_cells) : null;
  const L = {
    cover: cover ? layer('cover', 'what each static guard is proved to see', true) : null,
    cells: layer('cells', cover ? 'cells held by mobile guards' : 'cells', true),
    pieces: layer('pieces', 'partition pieces', false),
    zones: layer('zones', 'dynamic zones D_j and pockets', true),
    roadmaps: layer('roadmaps', 'roadmaps: spokes and shadow rays', true),
    walls: layer('walls', null, true),
    witnesses: cover ? layer('witnesses', 'lower bound witnesses', true) : null,
    guards: layer('guards', 'guards', true),
    sim: layer('sim', null, true),
  };
  for (const p of data.pieces) el('polygon', { points: pts(p), class: 'piece-outline' }, L.pieces);

  // Markers keep their size on screen: each a group scaled by the plan units per pixel.
  const markers = [];
  function marker(parent, p, build, attrs) {
    const g = el('g', attrs || {}, parent);
    build(g);
    const m = { g: g, x: p[0], y: -p[1] };
    markers.push(m);
    return m;
  }
  const square = (s) => (g) => el('rect', { x: -s, y: -s, width: 2 * s, height: 2 * s }, g);
  const diamond = (s) => (g) => el('polygon', { points: '0,' + -s + ' ' + s + ',0 0,' + s + ' ' + -s + ',0' }, g);
  const dot = (s) => (g) => el('circle', { r: s }, g);
  const cross = (s) => (g) => el('path', { d: 'M' + -s + ',' + -s + 'L' + s + ',' + s + 'M' + -s + ',' + s + 'L' + s + ',' + -s }, g);

  // ---- cells and their guards
  const cellShape = [];
  let clip = 0;
  data.cells.forEach((c, i) => {
    if (showCells && !showCells.has(i)) return;
    const mobile = c.kind === 'mobile';
    cellShape[i] = el('polygon', {
      points: pts(c.ring), class: 'cell', 'data-cell': i,
      fill: mobile ? 'hsl(' + hue(i) + ',70%,78%)' : 'hsl(' + hue(i) + ',55%,70%)', 'fill-opacity': 0.55,
    }, L.cells);
    for (const gi of c.guards) {
      const g = data.guards[gi];
      if (g.kind === 'static') {
        marker(L.guards, g.at, square(4.5), { class: 'guard static', 'data-cell': i });
        continue;
      }
      const id = 'clip-' + clip++;
      const cp = el('clipPath', { id: id }, L.zones);
      el('polygon', { points: pts(g.ring) }, cp);
      for (const s of g.spokes) {
        if (s.radius > 0)
          el('line', { x1: s.corner[0], y1: -s.corner[1], x2: s.end[0], y2: -s.end[1], class: 'zone',
                       'stroke-width': 2 * s.radius, 'clip-path': 'url(#' + id + ')' }, L.zones);
        if (s.pocket.length >= 3) el('polygon', { points: pts(s.pocket), class: 'pocket' }, L.zones);
        el('line', { x1: s.corner[0], y1: -s.corner[1], x2: s.end[0], y2: -s.end[1], class: 'ray' }, L.roadmaps);
        el('polyline', { points: pts(s.path), class: 'spoke' }, L.roadmaps);
        const end = s.path[s.path.length - 1];
        marker(L.roadmaps, end, dot(3), { fill: '#e65100' });
      }
      marker(L.guards, g.at, diamond(7), { class: 'guard mobile', 'data-cell': i });
    }
  });

  // ---- the static cover
  if (cover) {
    cover.pieces.forEach((p) => {
      el('polygon', { points: pts(p.ring), class: 'cell cover-piece', 'data-guard': p.guard,
                      fill: 'hsl(' + hue(p.guard) + ',60%,68%)', 'fill-opacity': 0.55 }, L.cover);
    });
    cover.guards.forEach((p, i) => marker(L.guards, p, square(4.5), { class: 'guard static', 'data-guard': i }));
    // Patrols: a guard at the point of the segment nearest to the intruder.
    (cover.patrols || []).forEach((s, k) => {
      el('polyline', { points: pts(s), class: 'patrol', stroke: 'hsl(' + hue(cover.guards.length + k) + ',70%,35%)',
                       'stroke-width': 3, fill: 'none' }, L.guards);
    });
    cover.witnesses.forEach((p) => marker(L.witnesses, p, cross(4), { class: 'witness' }));
  }

  // ---- walls and holes on top of the fills
  el('polygon', { points: pts(data.outer), class: 'wall' }, L.walls);
  for (const h of data.holes) el('polygon', { points: pts(h), class: 'hole' }, L.walls);

  // ---- view: pan and zoom through the viewBox (same aspect as the element)
  const view = { x: 0, y: 0, w: 1, h: 1 };
  const size = () => {
    const r = svg.getBoundingClientRect();
    return { w: Math.max(1, r.width), h: Math.max(1, r.height), left: r.left, top: r.top };
  };
  const upp = () => view.w / size().w;
  function fit() {
    const s = size(), pad = 0.04 * span;
    const w = x1 - x0 + 2 * pad, h = y1 - y0 + 2 * pad;
    const scale = Math.max(w / s.w, h / s.h);
    view.w = s.w * scale; view.h = s.h * scale;
    view.x = (x0 + x1) / 2 - view.w / 2; view.y = (y0 + y1) / 2 - view.h / 2;
    apply();
  }
  let pending = false;
  function apply() {
    svg.setAttribute('viewBox', view.x + ' ' + view.y + ' ' + view.w + ' ' + view.h);
    if (!pending) { pending = true; requestAnimationFrame(redraw); }
  }
  function redraw() {
    pending = false;
    const u = upp();
    for (const m of markers) m.g.setAttribute('transform', 'translate(' + m.x + ',' + m.y + ') scale(' + u + ')');
    // scale bar: a round length of at most 140 px
    const limit = 140 * u, p = Math.pow(10, Math.floor(Math.log10(limit)));
    const len = [5, 2, 1].map((k) => k * p).find((v) => v <= limit) || p;
    $('scale-bar').style.width = (len / u).toFixed(1) + 'px';
    $('scale-label').textContent = +len.toPrecision(6) + ' ' + units;
  }
  function zoomAt(cx, cy, factor) {
    const s = size(), u = upp();
    const px = view.x + (cx - s.left) * u, py = view.y + (cy - s.top) * u;
    const w = Math.min(Math.max(view.w * factor, span * 1e-6), span * 50);
    const f = w / view.w;
    view.x = px - (px - view.x) * f; view.y = py - (py - view.y) * f;
    view.w *= f; view.h *= f;
    apply();
  }
  svg.addEventListener('wheel', (e) => { e.preventDefault(); zoomAt(e.clientX, e.clientY, Math.exp(e.deltaY * 0.0015)); },
                       { passive: false });
  let drag = null, dragged = false;
  svg.addEventListener('pointerdown', (e) => { drag = { x: e.clientX, y: e.clientY, vx: view.x, vy: view.y, on: false }; dragged = false; });
  svg.addEventListener('pointermove', (e) => {
    if (drag && (e.buttons & 1)) {
      if (!drag.on && Math.hypot(e.clientX - drag.x, e.clientY - drag.y) > 3) {
        drag.on = true; svg.setPointerCapture(e.pointerId); svg.classList.add('dragging');
      }
      if (drag.on) {
        const u = upp();
        view.x = drag.vx - (e.clientX - drag.x) * u; view.y = drag.vy - (e.clientY - drag.y) * u;
        apply();
      }
    }
    hover(e);
  });
  const endDrag = () => { if (drag && drag.on) dragged = true; drag = null; svg.classList.remove('dragging'); };
  svg.addEventListener('pointerup', endDrag);
  svg.addEventListener('pointercancel', endDrag);
  svg.addEventListener('pointerleave', () => { $('tip').hidden = true; });
  $('zoom-in').onclick = () => { const s = size(); zoomAt(s.left + s.w / 2, s.top + s.h / 2, 1 / 1.5); };
  $('zoom-out').onclick = () => { const s = size(); zoomAt(s.left + s.w / 2, s.top + s.h / 2, 1.5); };
  $('zoom-fit').onclick = fit;
  document.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'INPUT') return;
    const s = size();
    if (e.key === '+' || e.key === '=') zoomAt(s.left + s.w / 2, s.top + s.h / 2, 1 / 1.5);
    else if (e.key === '-') zoomAt(s.left + s.w / 2, s.top + s.h / 2, 1.5);
    else if (e.key === '0') fit();
    else if (e.key === ' ' && sim) { e.preventDefault(); toggle(); }
  });
  window.addEventListener('resize', () => {
    const s = size(), cx = view.x + view.w / 2, cy = view.y + view.h / 2, u = upp();
    view.w = s.w * u; view.h = s.h * u; view.x = cx - view.w / 2; view.y = cy - view.h / 2;
    apply();
  });

  // ---- details
  const target = (e) => {
    let t = e.target;
    while (t && t !== svg) {
      if (t.hasAttribute && (t.hasAttribute('data-cell') || t.hasAttribute('data-guard'))) return t;
      t = t.parentNode;
    }
    return null;
  };
  function describe(t) {
    if (t.hasAttribute('data-cell')) {
      const c = data.cells[+t.getAttribute('data-cell')];
      return 'cell ' + c.id + ' \u00b7 ' + c.kind + ' \u00b7 V_g*/V_e ' + c.speed_text + ' \u00b7 ' + c.status;
    }
    const i = +t.getAttribute('data-guard');
    return 'static guard ' + i + ' at ' + xy(cover.guards[i]);
  }
  function hover(e) {
    const t = target(e), tip = $('tip');
    if (!t || (drag && drag.on)) { tip.hidden = true; return; }
    const s = size();
    tip.textContent = describe(t);
    tip.style.left = (e.clientX - s.left + 14) + 'px';
    tip.style.top = (e.clientY - s.top + 12) + 'px';
    tip.hidden = false;
  }
  let selected = null;
  function rows(list) {
    const dl = document.createElement('dl');
    for (const [k, v] of list) {
      const dt = document.createElement('dt'), dd = document.createElement('dd');
      dt.textContent = k; dd.textContent = v;
      dl.appendChild(dt); dl.appendChild(dd);
    }
    return dl;
  }
  function show(heading, list) {
    const box = $('details');
    box.replaceChildren();
    const h = document.createElement('h2');
    h.textContent = heading;
    box.appendChild(h);
    box.appendChild(rows(list));
  }
  function selectCell(i) {
    if (selected) selected.classList.remove('selected');
    selected = cellShape[i] || null;
    if (selected) { selected.classList.add('selected'); selected.parentNode.appendChild(selected); }
    const c = data.cells[i];
    const list = [['kind', c.kind === 'split' ? 'split: ' + c.guards.length + ' guards' : c.kind + ' guard'],
                  ['pieces', c.pieces.join(', ')]];
    for (const gi of c.guards) {
      const g = data.guards[gi];
      if (g.kind === 'static') list.push(['guard ' + gi, 'static at ' + xy(g.at)]);
      else {
        list.push(['guard ' + gi, 'mobile, hub at ' + xy(g.at) + ', ' + g.spokes.length + ' spokes']);
        list.push(['radii r_j', g.spokes.map((s) => num(s.radius)).join(', ') + ' ' + units]);
      }
    }
    list.push(['V_g*/V_e', c.speed_text + (c.speed_ratio > 0 ? ' (proved, rounded up)' : ' (static)')]);
    const mobile = c.guards.map((gi) => data.guards[gi]).filter((g) => g.kind === 'mobile');
    if (mobile.length) list.push(['V_g*', mobile.map((g) => g.guard_speed_text).join(', ') + ' at V_e = ' + data.evader_speed]);
    list.push(['proof', c.status + (c.subcells ? ' (' + c.subcells + ' sub-cells)' : '')]);
    show('Cell ' + c.id, list);
  }
  function selectGuard(i) {
    if (selected) selected.classList.remove('selected');
    selected = null;
    const pieces = cover.pieces.filter((p) => p.guard === i).length;
    show('Static guard ' + i, [['at', xy(cover.guards[i])], ['proof pieces', String(pieces)],
                               ['V_g*/V_e', '0 (static)'], ['cover', cover.verdict + ', check ' + cover.check],
                               ['static guards needed', '\u2265 ' + cover.lower_bound]]);
  }
  svg.addEventListener('click', (e) => {
    if (dragged) { dragged = false; return; }
    const t = target(e);
    if (!t) return;
    if (t.hasAttribute('data-cell')) selectCell(+t.getAttribute('data-cell'));
    else selectGuard(+t.getAttribute('data-guard'));
  });

  // ---- layers panel and key
  for (const l of layerList) {
    if (!l.g.childElementCount) continue;  // nothing of that kind in this plan
    const label = document.createElement('label'), box = document.createElement('input');
    box.type = 'checkbox'; box.checked = l.visible; box.id = 'toggle-' + l.id;
    box.onchange = () => { l.g.style.display = box.checked ? '' : 'none'; };
    label.appendChild(box); label.appendChild(document.createTextNode(' ' + l.label));
    $('layers').appendChild(label);
  }
  function key(swatch, text) {
    const row = document.createElement('div');
    row.innerHTML = '<svg width="22" height="14" viewBox="-11 -7 22 14">' + swatch + '</svg>';
    row.appendChild(document.createTextNode(text));
    $('key').appendChild(row);
  }
  const anyStatic = data.guards.some((g) => g.kind === 'static') || cover;
  if (cover) key('<rect x="-9" y="-6" width="18" height="12" fill="hsl(137,60%,68%)" fill-opacity=".55"/>', 'seen by one static guard (proved)');
  if (!cover || cover.mobile_cells.length) key('<rect x="-9" y="-6" width="18" height="12" fill="hsl(250,55%,70%)" fill-opacity=".55" stroke="#333"/>', 'cell: held by one guard');
  key('<line x1="-10" y1="0" x2="10" y2="0" stroke="#000" stroke-width="2"/>', 'wall');
  if (data.holes.length) key('<rect x="-9" y="-6" width="18" height="12" fill="#9a9a9a" stroke="#000"/>', 'hole');
  if (anyStatic) key('<rect x="-4.5" y="-4.5" width="9" height="9" fill="#0d47a1"/>', 'static guard');
  if (mobileGuards) {
    key('<polygon points="0,-6 6,0 0,6 -6,0" fill="#b71c1c"/>', 'mobile guard\u2019s hub');
    key('<line x1="-10" y1="0" x2="8" y2="0" stroke="#e65100" stroke-width="2"/><circle cx="8" r="3" fill="#e65100"/>', 'spoke and its end');
    key('<line x1="-8" y1="0" x2="8" y2="0" stroke="#00acc1" stroke-opacity=".3" stroke-width="10" stroke-linecap="round"/><line x1="-8" y1="0" x2="8" y2="0" stroke="#00838f"/>', 'shadow ray l_j, zone D_j (radius r_j)');
    key('<rect x="-9" y="-6" width="18" height="12" fill="#7e57c2" fill-opacity=".3"/>', 'pocket: guard at spoke end');
  }
  if (cover) key('<path d="M-4,-4L4,4M-4,4L4,-4" stroke="#d00000" stroke-width="1.5"/>', 'lower bound: no point sees two');

  // ---- simulation playback
  const sim = data.simulation || null;
  let frame = 0, playing = false, last = 0;
  let intruder = null;
  const moving = [];
  const colours = ['#e08a00', '#ffd54f', '#d00000'];
  const words = ['seen by its own cell\u2019s guard', 'seen by another guard', 'out of sight'];
  function setFrame(k) {
    frame = Math.max(0, Math.min(sim.times.length - 1, k | 0));
    const p = sim.intruder[frame];
    intruder.x = p[0]; intruder.y = -p[1];
    intruder.g.firstChild.setAttribute('fill', colours[sim.state[frame]]);
    sim.positions[frame].forEach((q, j) => { if (q) { moving[j].x = q[0]; moving[j].y = -q[1]; } });
    $('frame').value = frame;
    $('time').textContent = 't = ' + num(sim.times[frame]) + ' of ' + num(sim.times[sim.times.length - 1]) +
      ' \u00b7 intruder ' + words[sim.state[frame]];
    redraw();
  }
  function step(now) {
    if (!playing) return;
    if (!last) last = now;
    const advance = Math.floor((now - last) / 33);
    if (advance > 0) {
      last += advance * 33;
      if (frame + advance >= sim.times.length) { setFrame(sim.times.length - 1); toggle(); return; }
      setFrame(frame + advance);
    }
    requestAnimationFrame(step);
  }
  function toggle() {
    playing = !playing;
    $('play').textContent = playing ? 'pause' : 'play';
    if (playing) {
      if (frame >= sim.times.length - 1) setFrame(0);
      last = 0;
      requestAnimationFrame(step);
    }
  }
  if (sim) {
    $('playback').hidden = false;
    for (let j = 0; j < sim.moving.length; ++j) moving.push(marker(L.sim, data.guards[sim.moving[j]].at, dot(5), { class: 'moving' }));
    intruder = marker(L.sim, sim.intruder[0], dot(6), { id: 'intruder' });
    $('frame').max = sim.times.length - 1;
    $('frame').addEventListener('input', () => { if (playing) toggle(); setFrame(+$('frame').value); });
    $('play').onclick = toggle;
    $('sim-summary').textContent = sim.steps + ' steps; in sight ' + (100 * sim.in_sight_share).toFixed(2) +
      '% (by its own cell\u2019s guard ' + (100 * sim.own_guard_share).toFixed(2) + '%); moving guards blue; intruder orange: seen by its cell\u2019s guard, yellow: by another, red: lost';
    key('<circle r="5" fill="#1f5fbf"/>', 'mobile guard (playback)');
    key('<circle r="5" fill="#e08a00" stroke="#000"/>', 'intruder (red: out of sight)');
  }

  // For tests and scripts: the view, and plan coordinates to page pixels.
  window.guardspeedViewer = {
    data: data,
    view: () => ({ x: view.x, y: view.y, w: view.w, h: view.h }),
    toScreen: (x, y) => { const s = size(), u = upp(); return [s.left + (x - view.x) / u, s.top + (-y - view.y) / u]; },
    frame: () => frame,
    playing: () => playing,
  };
  fit();
  if (sim) setFrame(0);
})();
