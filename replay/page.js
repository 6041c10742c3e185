// rcrs-replay page: reads the embedded game (replay/README.md "Page data"), rebuilds any step from keyframes
// and draws it into the SVG. No framework, no network.
'use strict';
(function () {
  const $ = (id) => document.getElementById(id);
  const SVG = 'http://www.w3.org/2000/svg';
  const KEY_EVERY = 20;  // a keyframe (a full copy of the state) every 20 steps
  const FIERY = ['unburnt', 'heating', 'burning', 'inferno', 'water-damaged', 'minor damage',
    'moderate damage', 'severe damage', 'burnt out'];
  const TYPE = { 4354: 'road', 4355: 'blockade', 4356: 'building', 4357: 'refuge', 4358: 'hydrant',
    4359: 'gas station', 4360: 'fire station', 4361: 'ambulance centre', 4362: 'police office',
    4363: 'civilian', 4364: 'fire brigade', 4365: 'ambulance team', 4366: 'police force' };
  const isBuilding = (u) => u === 4356 || (u >= 4357 && u <= 4362 && u !== 4358);
  const burning = (f) => f >= 1 && f <= 3;

  function fail(message) {
    const e = $('error');
    e.hidden = false;
    e.textContent = 'This replay cannot be shown: ' + message;
    throw new Error(message);
  }

  let D;
  try {
    D = JSON.parse($('replay-data').textContent);
  } catch (err) {
    fail('the embedded data is not valid JSON (' + err.message + ')');
  }
  if (!D || !D.meta || !D.areas || !Array.isArray(D.frames) || D.frames.length !== D.meta.steps) {
    fail('the embedded data is incomplete');
  }
  const T = D.meta.steps;
  const A = D.areas;
  const nA = A.id.length;
  const index = new Map();
  A.id.forEach((id, i) => index.set(id, i));

  // ---- state: buildings in typed arrays by area index, humans and blockades in maps ---------------------
  function emptyState() {
    return { fiery: new Int8Array(nA), temp: new Int32Array(nA), humans: new Map(), blockades: new Map() };
  }
  function cloneState(s) {
    return { fiery: s.fiery.slice(), temp: s.temp.slice(), humans: new Map(s.humans), blockades: new Map(s.blockades) };
  }
  function apply(s, f) {
    const b = f.b;
    if (b) for (let i = 0; i < b.length; i += 3) {
      const k = index.get(b[i]);
      if (k !== undefined) { s.fiery[k] = b[i + 1]; s.temp[k] = b[i + 2]; }
    }
    const h = f.h;
    if (h) for (let i = 0; i < h.length; i += 7) {
      s.humans.set(h[i], { id: h[i], urn: h[i + 1], pos: h[i + 2], x: h[i + 3], y: h[i + 4], water: h[i + 5], hp: h[i + 6] });
    }
    if (f.k) for (const k of f.k) s.blockades.set(k[0], { id: k[0], pos: k[1], cost: k[2], apexes: k.slice(3) });
    if (f.kg) for (const id of f.kg) s.blockades.delete(id);
  }
  const keys = [];
  let state = emptyState();
  apply(state, D.f0);
  keys.push(cloneState(state));
  for (let t = 1; t <= T; t++) {
    if (D.frames[t - 1].t !== t) fail('frame ' + t + ' is labelled step ' + D.frames[t - 1].t);
    apply(state, D.frames[t - 1]);
    if (t % KEY_EVERY === 0) keys.push(cloneState(state));
  }
  let tankMax = 0;
  for (const h of keys[0].humans.values()) tankMax = Math.max(tankMax, h.water);

  // ---- decisions: per step, per agent; believed fires carried forward when unchanged --------------------
  const agentsWithBelief = new Set();
  {
    const last = new Map();
    for (const f of D.frames) {
      if (!f.d) continue;
      for (const d of f.d) {
        if (d.bf) { d.bf = new Set(d.bf); last.set(d.a, d.bf); }
        else if (last.has(d.a)) d.bf = last.get(d.a);
        if (d.bf) agentsWithBelief.add(d.a);
      }
    }
  }

  // ---- the map ----------------------------------------------------------------------------------------------
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const p of A.poly) for (let i = 0; i < p.length; i += 2) {
    minX = Math.min(minX, p[i]); maxX = Math.max(maxX, p[i]);
    minY = Math.min(minY, p[i + 1]); maxY = Math.max(maxY, p[i + 1]);
  }
  if (!isFinite(minX)) fail('the map has no polygons');
  const sx = (x) => ((x - minX) / 1000).toFixed(1);
  const sy = (y) => ((maxY - y) / 1000).toFixed(1);
  const W = (maxX - minX) / 1000, H = (maxY - minY) / 1000;
  const map = $('map');
  map.setAttribute('viewBox', `-5 -5 ${W + 10} ${H + 10}`);
  const R = Math.max(W, H) / 250;  // agent radius, m

  function el(name, attrs, parent) {
    const e = document.createElementNS(SVG, name);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  const buildingEls = new Array(nA).fill(null);
  for (let i = 0; i < nA; i++) {
    const p = A.poly[i];
    let d = '';
    for (let j = 0; j < p.length; j += 2) d += (j ? 'L' : 'M') + sx(p[j]) + ' ' + sy(p[j + 1]);
    const u = A.urn[i];
    if (isBuilding(u)) {
      let cls = 'b f0';
      if (u === 4357) cls += ' refuge';
      if (u === 4360) cls += ' station';
      buildingEls[i] = el('path', { d: d + 'Z', class: cls, 'data-id': A.id[i] }, $('buildings'));
      buildingEls[i].baseClass = cls.slice(4);  // the classes after "b f0", with their leading space
    } else {
      el('path', { d: d + 'Z', class: u === 4358 ? 'road hydrant' : 'road', 'data-id': A.id[i] }, $('roads'));
    }
  }

  // ---- the score chart --------------------------------------------------------------------------------------
  const chart = $('chart');
  const CW = 1000, CH = 90, PAD = 28;
  chart.setAttribute('viewBox', `0 0 ${CW} ${CH}`);
  chart.setAttribute('preserveAspectRatio', 'none');
  const scores = D.frames.map((f) => (typeof f.s === 'number' ? f.s : null));
  const known = scores.filter((s) => s !== null);
  const lo = known.length ? Math.min(...known) : 0, hi = known.length ? Math.max(...known) : 1;
  const span = hi - lo || 1;
  const cx = (t) => PAD + (CW - 2 * PAD) * (T > 0 ? t / T : 0);
  const cy = (s) => CH - 14 - (CH - 24) * (s - lo) / span;
  el('line', { x1: PAD, y1: CH - 14, x2: CW - PAD, y2: CH - 14, class: 'axis' }, chart);
  if (known.length) {
    const pts = [];
    scores.forEach((s, i) => { if (s !== null) pts.push(cx(i + 1).toFixed(1) + ',' + cy(s).toFixed(1)); });
    el('polyline', { points: pts.join(' '), class: 'curve' }, chart);
    el('text', { x: 2, y: 12 }, chart).textContent = hi.toFixed(3);
    el('text', { x: 2, y: CH - 14 }, chart).textContent = lo.toFixed(3);
    el('text', { x: CW - PAD - 200, y: CH - 2 }, chart).textContent = 'score: ' + D.meta.score_source;
  } else {
    el('text', { x: PAD, y: CH / 2 }, chart).textContent = 'no score in this game';
  }
  const cursor = el('line', { x1: PAD, y1: 2, x2: PAD, y2: CH - 14, class: 'cursor' }, chart);

  // ---- controls ---------------------------------------------------------------------------------------------
  $('title').textContent = D.meta.title;
  $('source').textContent = D.meta.kind + ': ' + D.meta.source + (D.meta.decisions ? ' + decisions: ' + D.meta.decisions : ' (no decision log)');
  $('steps').textContent = T;
  const slider = $('slider');
  slider.max = T;
  for (const a of [...agentsWithBelief].sort((x, y) => x - y)) {
    const o = document.createElement('option');
    o.value = a; o.textContent = 'agent ' + a;
    $('belief').appendChild(o);
  }

  let current = 0;
  let selected = null;  // {kind: 'area'|'agent', id}
  const agentEls = new Map();

  function goTo(t) {
    t = Math.max(0, Math.min(T, Math.round(t)));
    if (t === current + 1) {
      apply(state, D.frames[t - 1]);
    } else if (t !== current) {
      const k = Math.floor(t / KEY_EVERY);
      state = cloneState(keys[k]);
      for (let s = k * KEY_EVERY + 1; s <= t; s++) apply(state, D.frames[s - 1]);
    }
    current = t;
    render();
  }

  function decisionsAt(t) { return t >= 1 ? D.frames[t - 1].d || [] : []; }
  function beliefAt(t) {
    const who = $('belief').value;
    let set = null;
    for (const d of decisionsAt(t)) {
      if (!d.bf || (who !== 'team' && String(d.a) !== who)) continue;
      if (!set) set = new Set();
      for (const b of d.bf) set.add(b);
    }
    return set;  // null: no belief logged this step
  }

  function render() {
    const t = current;
    slider.value = t;
    $('step').textContent = t;
    document.body.dataset.step = t;
    const score = t >= 1 ? scores[t - 1] : null;
    $('score').textContent = score !== null ? 'score ' + score.toFixed(4) : '';
    const x = cx(t).toFixed(1);
    cursor.setAttribute('x1', x); cursor.setAttribute('x2', x);

    const belief = beliefAt(t);
    let nBurning = 0, nUnknown = 0, nPhantom = 0;
    for (let i = 0; i < nA; i++) {
      const e = buildingEls[i];
      if (!e) continue;
      const f = state.fiery[i];
      let cls = 'b f' + f + e.baseClass;
      if (burning(f)) nBurning++;
      if (belief) {
        const believed = belief.has(A.id[i]);
        if (burning(f) && !believed) { cls += ' unknown'; nUnknown++; }
        else if (!burning(f) && believed) { cls += ' phantom'; nPhantom++; }
      }
      if (selected && selected.kind === 'area' && selected.id === A.id[i]) cls += ' sel';
      if (e.cls !== cls) { e.setAttribute('class', cls); e.cls = cls; }
    }

    // Blockades: few, redrawn whole.
    const gb = $('blockades');
    gb.textContent = '';
    for (const b of state.blockades.values()) {
      let d = '';
      for (let j = 0; j + 1 < b.apexes.length; j += 2) d += (j ? 'L' : 'M') + sx(b.apexes[j]) + ' ' + sy(b.apexes[j + 1]);
      if (d) el('path', { d: d + 'Z', class: 'blockade', 'data-id': b.id }, gb);
    }

    // Agents: one circle each, moved in place.
    const seen = new Set();
    for (const h of state.humans.values()) {
      seen.add(h.id);
      let c = agentEls.get(h.id);
      if (!c) {
        c = el('circle', { r: h.urn === 4364 ? R : R * 0.6, 'data-id': h.id }, $('agents'));
        agentEls.set(h.id, c);
      }
      let cls = 'agent ' + (h.urn === 4364 ? 'fb' : h.urn === 4363 ? 'civ' : 'other');
      if (h.urn === 4364 && h.water === 0) cls += ' empty';
      if (selected && selected.kind === 'agent' && selected.id === h.id) cls += ' sel';
      c.setAttribute('cx', sx(h.x)); c.setAttribute('cy', sy(h.y));
      if (c.cls !== cls) { c.setAttribute('class', cls); c.cls = cls; }
      // A brigade's fill fades with its tank.
      const fill = h.urn === 4364 && tankMax > 0 && h.water > 0 ? (0.3 + 0.7 * Math.min(1, h.water / tankMax)).toFixed(2) : '1';
      if (c.fill !== fill) { c.setAttribute('fill-opacity', fill); c.fill = fill; }
    }
    for (const [id, c] of agentEls) if (!seen.has(id)) { c.remove(); agentEls.delete(id); }

    // Lines: each brigade's own target, the station's assignments, and the extinguishes sent this step.
    const gl = $('lines');
    gl.textContent = '';
    const line = (from, to, cls) => {
      const h = state.humans.get(from);
      const k = index.get(to);
      if (!h || k === undefined) return;
      el('line', { x1: sx(h.x), y1: sy(h.y), x2: sx(A.xy[2 * k]), y2: sy(A.xy[2 * k + 1]), class: cls }, gl);
    };
    for (const d of decisionsAt(t)) {
      if (d.own) line(d.a, d.own, 'own');
      if (d.as) for (let i = 0; i < d.as.length; i += 2) if (d.as[i + 1]) line(d.as[i], d.as[i + 1], 'assign');
    }
    const actions = t >= 1 ? D.frames[t - 1].x || [] : [];
    for (const a of actions) if (a[1] === 'extinguish') line(a[0], a[2], 'ext');

    $('summary').innerHTML = '<h2>Step ' + t + '</h2>' + nBurning + ' buildings burning' +
      (belief ? ', ' + nUnknown + ' of them not believed by ' + ($('belief').value === 'team' ? 'the team' : 'agent ' + $('belief').value) +
        ', ' + nPhantom + ' believed burning that are not' : (D.meta.decisions ? ', no belief logged at this step' : '')) +
      '; ' + actions.filter((a) => a[1] === 'extinguish').length + ' extinguish commands sent';
    if (selected) showDetails();
  }

  // ---- details ----------------------------------------------------------------------------------------------
  function row(k, v) { return '<tr><td>' + k + '</td><td>' + v + '</td></tr>'; }
  function esc(s) { return String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c])); }
  function showDetails() {
    const t = current;
    let html = '<h2>Details</h2><table>';
    if (selected.kind === 'area') {
      const k = index.get(selected.id);
      const u = A.urn[k];
      html += row('id', selected.id) + row('type', TYPE[u] || u);
      if (isBuilding(u)) {
        html += row('ground area', A.ground[k] + ' m²') + row('total area', A.total[k] + ' m²') + row('floors', A.floors[k]);
        html += row('fieryness', state.fiery[k] + ' (' + FIERY[state.fiery[k]] + ')') + row('temperature', state.temp[k] + ' °C');
        const own = [], assigned = [], ext = [], believers = [];
        for (const d of decisionsAt(t)) {
          if (d.own === selected.id) own.push(d.a);
          if (d.as) for (let i = 0; i < d.as.length; i += 2) if (d.as[i + 1] === selected.id) assigned.push(d.as[i]);
          if (d.bf && d.bf.has(selected.id)) believers.push(d.a);
        }
        for (const a of (t >= 1 ? D.frames[t - 1].x || [] : [])) if (a[1] === 'extinguish' && a[2] === selected.id) ext.push(a[0] + ' (' + a[3] + ' l)');
        html += row('targeted by', own.join(', ') || '–') + row('assigned by the station to', assigned.join(', ') || '–');
        html += row('extinguished by', ext.join(', ') || '–') + row('believed burning by', believers.join(', ') || '–');
      }
    } else {
      const h = state.humans.get(selected.id);
      if (!h) { html += row('id', selected.id) + row('state', 'not in the world at this step'); }
      else {
        html += row('id', h.id) + row('type', TYPE[h.urn] || h.urn) + row('position', h.pos) + row('x, y', (h.x / 1000).toFixed(1) + ', ' + (h.y / 1000).toFixed(1) + ' m');
        if (h.water >= 0) html += row('water', h.water + (tankMax ? ' / ' + tankMax : ''));
        if (h.hp >= 0) html += row('hp', h.hp);
      }
      for (const a of (t >= 1 ? D.frames[t - 1].x || [] : [])) if (a[0] === selected.id) html += row('sent', esc(a[1]) + (a[2] ? ' ' + a[2] : '') + (a[1] === 'extinguish' ? ' (' + a[3] + ' l)' : ''));
      const d = decisionsAt(t).find((x) => x.a === selected.id);
      if (d) {
        html += row('mode', esc(d.m)) + row('decided', esc(d.act) + (d.tg ? ' ' + d.tg : '')) + row('own target', d.own || '–');
        if (d.why) html += row('why', esc(d.why));
        if (d.w !== undefined) html += row('believed water', d.w);
        if (d.bf) {
          let unknown = 0;
          for (let i = 0; i < nA; i++) if (buildingEls[i] && burning(state.fiery[i]) && !d.bf.has(A.id[i])) unknown++;
          html += row('believed fires', d.bf.size) + row('true fires it does not know', unknown);
        }
      } else if (D.meta.decisions) {
        html += row('decision', 'none logged at this step');
      }
    }
    $('details').innerHTML = html + '</table>';
  }

  map.addEventListener('click', (ev) => {
    const id = ev.target.getAttribute && ev.target.getAttribute('data-id');
    if (id === null || id === undefined) return;
    const n = Number(id);
    selected = ev.target.tagName === 'circle' ? { kind: 'agent', id: n } : index.has(n) ? { kind: 'area', id: n } : null;
    render();
  });

  // ---- playback ---------------------------------------------------------------------------------------------
  let playing = false, lastTick = 0, acc = 0;
  function tick(now) {
    if (!playing) return;
    const rate = Number($('speed').value);
    acc += lastTick ? (now - lastTick) / 1000 : 0;
    lastTick = now;
    const n = Math.floor(acc * rate);
    if (n > 0) { acc -= n / rate; goTo(current + n); }
    if (current >= T) { setPlaying(false); return; }
    requestAnimationFrame(tick);
  }
  function setPlaying(p) {
    playing = p;
    $('play').innerHTML = p ? '&#10074;&#10074;' : '&#9654;';
    if (p) { if (current >= T) goTo(0); lastTick = 0; acc = 0; requestAnimationFrame(tick); }
  }
  $('play').addEventListener('click', () => setPlaying(!playing));
  slider.addEventListener('input', () => goTo(Number(slider.value)));
  $('belief').addEventListener('change', render);
  chart.addEventListener('click', (ev) => {
    const r = chart.getBoundingClientRect();
    const x = (ev.clientX - r.left) / r.width * CW;
    goTo((x - PAD) / (CW - 2 * PAD) * T);
  });
  document.addEventListener('keydown', (ev) => {
    if (ev.target.tagName === 'SELECT') return;
    if (ev.key === 'ArrowRight') { goTo(current + 1); ev.preventDefault(); }
    else if (ev.key === 'ArrowLeft') { goTo(current - 1); ev.preventDefault(); }
    else if (ev.key === ' ') { setPlaying(!playing); ev.preventDefault(); }
  });

  // For tests and scripts: the step shown and the fires drawn at it.
  window.replay = {
    steps: T,
    step: () => current,
    goTo,
    burningDrawn: () => [...document.querySelectorAll('#buildings path.f1, #buildings path.f2, #buildings path.f3')]
      .map((e) => Number(e.getAttribute('data-id'))).sort((a, b) => a - b),
    // Milliseconds per step of stepping through every frame back to back (state, drawing and style/layout,
    // forced by reading a box), without waiting for animation frames: the page's own cost of one frame.
    measureStepCost: () => {
      goTo(0);
      const t0 = performance.now();
      for (let t = 1; t <= T; t++) { goTo(t); map.getBoundingClientRect(); document.body.offsetHeight; }
      return (performance.now() - t0) / Math.max(1, T);
    },
    // Steps through every frame with requestAnimationFrame and resolves to the frames per second reached.
    measureFps: () => new Promise((resolve) => {
      goTo(0);
      const t0 = performance.now();
      const next = () => {
        if (current >= T) { resolve(T / ((performance.now() - t0) / 1000)); return; }
        goTo(current + 1);
        requestAnimationFrame(next);
      };
      requestAnimationFrame(next);
    }),
  };
  render();
})();
