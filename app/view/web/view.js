// SPDX-License-Identifier: MIT
// fdisim's view of one run, or two overlaid (docs/VIEW.md). Live: the server's /api (status
// by server-sent events twice a second, then the new complete lines of each CSV). Report: the
// same page with window.FDISIM_REPORT holding the meta data and the (decimated) CSVs inline.
// The page's own state is on <body>: data-state, data-plots (uPlot charts drawn),
// data-last-step (the last recorded step of the first run on the plots), data-updates.
'use strict';

const REPORT = window.FDISIM_REPORT || null;
const RAD2DEG = 180 / Math.PI;
const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#17becf'];
const view = { runs: [], charts: [], follow: true, windowS: 30, statusHistory: [], updates: 0 };

// ---- data: CSV files read piece by piece ----------------------------------------------------
function newTable() { return { header: null, cols: {}, offset: 0, rows: 0 }; }

function addLines(table, text) {
  const lines = text.split('\n');
  for (const line of lines) {
    if (line === '') continue;
    const fields = line.split(',');
    if (!table.header) {
      table.header = fields;
      for (const name of fields) table.cols[name] = [];
      continue;
    }
    const h = table.header;
    for (let i = 0; i < h.length; ++i) {
      const v = fields[i];
      table.cols[h[i]].push(v === undefined || v === '' || v === 'nan' ? null : Number(v));
    }
    table.rows++;
  }
}

async function fetchFile(run, name) {
  let table = run.tables[name];
  if (!table) table = run.tables[name] = newTable();
  if (REPORT) {
    if (table.offset === 0 && run.inline.files[name] !== undefined) {
      addLines(table, run.inline.files[name]);
      table.offset = 1;
    }
    return table;
  }
  for (let guard = 0; guard < 64; ++guard) {
    // Bounded: a server that does not answer within 5 s is asked again at the next status.
    const res = await fetch(`api/run/${run.index}/file/${name}?from=${table.offset}`,
      { signal: AbortSignal.timeout(5000) });
    if (!res.ok) return table;  // not written yet
    const text = await res.text();
    const next = Number(res.headers.get('X-Next-Offset'));
    addLines(table, text);
    const got = next - table.offset;
    table.offset = next;
    if (got < (4 << 20) - 65536) break;  // the server sends at most 4 MiB per answer
  }
  return table;
}

function filesOf(run) {
  const m = run.meta;
  const names = ['aircraft_state.csv', 'actuator_commands.csv', 'surface_deflections.csv',
    'fault_truth.csv'];
  for (const d of m.diagnosers) names.push(`diagnosis_${d.name}.csv`);
  return names;
}

async function refreshData() {
  const reads = [];
  for (const run of view.runs) {
    for (const name of filesOf(run)) reads.push(fetchFile(run, name));
  }
  await Promise.all(reads);
}

// ---- charts ------------------------------------------------------------------------------
// A chart: a title, a y label, and series {file, column, label, scale, flag} drawn for each run.
function chartWidth() {
  const columns = window.innerWidth >= 1500 ? 3 : 2;
  return Math.max(320, Math.min(620, Math.floor((window.innerWidth - 40) / columns) - 14));
}

function seriesData(run, s) {
  const table = run.tables[s.file];
  if (!table || !table.header) return null;
  const x = table.cols['t_s'];
  if (s.constant !== undefined) return [x, x.map(() => s.constant)];
  const col = table.cols[s.column];
  if (!col) return null;
  const k = s.scale || 1;
  return [x, k === 1 ? col : col.map((v) => (v === null ? null : v * k))];
}

function buildData(spec) {
  // One table per (run, series): joined on time (the runs' and files' times may differ).
  const tables = [];
  for (const run of view.runs) {
    for (const s of spec.series) {
      const d = seriesData(run, s);
      tables.push(d || [[], []]);
    }
  }
  if (tables.length === 1) return tables[0];
  return uPlot.join(tables);
}

function makeChart(container, spec) {
  const series = [{ label: 't [s]' }];
  view.runs.forEach((run, r) => {
    spec.series.forEach((s, i) => {
      series.push({
        label: (view.runs.length > 1 ? `${'AB'[r]}: ` : '') + s.label,
        stroke: s.color || COLORS[i % COLORS.length],
        width: s.flag ? 1 : 1.25,
        dash: r === 1 ? [6, 4] : (s.constant !== undefined ? [2, 3] : undefined),
        paths: s.flag ? uPlot.paths.stepped({ align: 1 }) : undefined,
        scale: s.flag && spec.flagScale ? 'flag' : 'y',
        spanGaps: true,
        points: { show: false },
      });
    });
  });
  const axes = [{}, { label: spec.ylabel, size: 60, values: spec.values }];
  const scales = { x: { time: false } };
  if (spec.flagScale) {
    scales.flag = { range: [-0.1, 1.1] };
    axes.push({ scale: 'flag', side: 1, size: 30, grid: { show: false }, values: (u, v) => v.map((x) => (x === 0 || x === 1 ? x : '')) });
  }
  if (spec.range) scales.y = { range: spec.range };
  if (spec.targets) {
    // One tick per target index, -1 (none) included.
    scales.y = { range: [-1.3, spec.targets - 0.7] };
    axes[1].splits = () => Array.from({ length: spec.targets + 1 }, (_, i) => i - 1);
    axes[1].size = 80;
  }
  const div = document.createElement('div');
  div.className = 'plot';
  div.innerHTML = `<div class="title">${spec.title}</div>`;
  container.appendChild(div);
  const opts = {
    width: chartWidth(), height: 170, series, axes, scales,
    cursor: { sync: { key: 'fdisim', setSeries: false }, drag: { x: true, y: false, setScale: false } },
    legend: { live: true },
    hooks: { setSelect: [(u) => onSelect(u)] },
  };
  const u = new uPlot(opts, buildData(spec), div);
  u.fdisimSpec = spec;
  u.over.addEventListener('wheel', (e) => onWheel(u, e), { passive: false });
  u.over.addEventListener('dblclick', () => { view.follow = true; syncFollow(); applyWindow(); });
  view.charts.push(u);
  document.body.dataset.plots = String(view.charts.length);
  return u;
}

function setX(min, max) {
  view.xRange = [min, max];
  for (const u of view.charts) {
    if (u.fdisimSpec.wallTime) continue;
    u.setScale('x', { min, max });
  }
}
function onSelect(u) {
  // A drag over a chart: zoom every time chart to the dragged span.
  if (u.select.width < 2) return;
  const min = u.posToVal(u.select.left, 'x');
  const max = u.posToVal(u.select.left + u.select.width, 'x');
  u.setSelect({ left: 0, width: 0, top: 0, height: 0 }, false);
  view.follow = false;
  syncFollow();
  setX(min, max);
}
function onWheel(u, e) {
  if (u.fdisimSpec.wallTime) return;
  e.preventDefault();
  const { min, max } = u.scales.x;
  const span = max - min;
  let lo, hi;
  if (e.shiftKey || Math.abs(e.deltaX) > Math.abs(e.deltaY)) {
    const d = (e.deltaX || e.deltaY) > 0 ? 0.1 * span : -0.1 * span;
    lo = min + d; hi = max + d;
  } else {
    const at = u.posToVal(e.offsetX, 'x');
    const f = e.deltaY > 0 ? 1.25 : 0.8;
    lo = at - (at - min) * f; hi = at + (max - at) * f;
  }
  view.follow = false;
  syncFollow();
  setX(lo, hi);
}
function syncFollow() { document.getElementById('follow').checked = view.follow; }

function dataEnd() {
  let end = 0;
  for (const run of view.runs) {
    const t = run.tables['aircraft_state.csv'];
    if (t && t.rows) end = Math.max(end, t.cols['t_s'][t.rows - 1]);
  }
  return end;
}
function applyWindow() {
  if (!view.follow) {
    if (view.xRange) setX(view.xRange[0], view.xRange[1]);  // setData resets the scale
    return;
  }
  const end = dataEnd();
  const w = view.windowS;
  const start = w > 0 ? Math.max(0, end - w) : 0;
  setX(start, Math.max(end, start + 1e-3));
}

// ---- what to draw -----------------------------------------------------------------------------
function targetValues(targets) {
  return (u, vals) => vals.map((v) => {
    if (!Number.isInteger(v)) return '';
    if (v === -1) return 'none';
    return targets[v] !== undefined ? targets[v] : String(v);
  });
}

function flightSpecs(meta) {
  const S = 'aircraft_state.csv';
  const ref = meta.reference || null;
  const with_ref = (series, value, label) => (ref ? series.concat([{ file: S, constant: value, label, color: '#888' }]) : series);
  return [
    { title: 'altitude [m]', ylabel: 'm', series: with_ref([{ file: S, column: 'altitude_m', label: 'altitude' }], ref && ref.altitude_m, 'reference') },
    { title: 'airspeed [m/s]', ylabel: 'm/s', series: with_ref([{ file: S, column: 'airspeed_mps', label: 'V_T' }], ref && ref.airspeed_mps, 'reference') },
    { title: 'attitude [deg] (heading reference)', ylabel: 'deg', series: with_ref([
      { file: S, column: 'roll_rad', label: 'roll', scale: RAD2DEG },
      { file: S, column: 'pitch_rad', label: 'pitch', scale: RAD2DEG },
      { file: S, column: 'yaw_rad', label: 'yaw', scale: RAD2DEG }], ref && ref.heading_rad * RAD2DEG, 'heading ref') },
    { title: 'rates [deg/s]', ylabel: 'deg/s', series: [
      { file: S, column: 'p_radps', label: 'p', scale: RAD2DEG },
      { file: S, column: 'q_radps', label: 'q', scale: RAD2DEG },
      { file: S, column: 'r_radps', label: 'r', scale: RAD2DEG }] },
  ];
}

function surfaceSpecs(meta) {
  return meta.surfaces.map((s) => ({
    title: `${s} [deg]`, ylabel: 'deg', flagScale: true,
    series: [
      { file: 'actuator_commands.csv', column: `${s}_cmd_rad`, label: 'command', scale: RAD2DEG },
      { file: 'surface_deflections.csv', column: `${s}_rad`, label: 'position', scale: RAD2DEG },
      { file: 'fault_truth.csv', column: `${s}_faulty`, label: 'faulty', flag: true, color: '#000' }],
  }));
}

function diagnoserSpecs(d, header) {
  const f = `diagnosis_${d.name}.csv`;
  const specs = [
    { title: `${d.name}: alarm`, ylabel: '0/1', range: [-0.1, 1.1], series: [
      { file: f, column: 'fault_detected', label: 'alarm', flag: true },
      { file: 'fault_truth.csv', column: 'active_faults', label: 'faults active (truth)', flag: true, color: '#000' }] },
    { title: `${d.name}: isolated target vs truth`, ylabel: 'target', values: targetValues(d.targets || []),
      targets: (d.targets || []).length, series: [
      { file: f, column: 'isolated', label: 'isolated', flag: true },
      { file: f, column: 'under_test', label: 'under test', flag: true, color: '#aaa' },
      { file: f, column: 'truth_target', label: 'truth', flag: true, color: '#000' }] },
  ];
  const cols = header || [];
  if (d.plots && d.plots.length) {
    for (const p of d.plots) {
      const series = p.signals.filter((s) => !header || cols.includes(s)).map((s) => ({ file: f, column: s, label: s, scale: p.scale }));
      if (series.length) specs.push({ title: `${d.name}: ${p.ylabel}`, ylabel: '', series });
    }
  } else {
    for (const c of cols.slice(6, 10)) specs.push({ title: `${d.name}: ${c}`, ylabel: '', series: [{ file: f, column: c, label: c }] });
  }
  return specs;
}

function coordinatorSpecs() {
  return [
    { title: 'step vs wall time [s]', ylabel: 'step', wallTime: true, series: [{ label: 'step', key: 'step' }] },
    { title: 'real-time factor (last 3 s) vs wall time [s]', ylabel: 'x', wallTime: true, series: [{ label: 'RTF', key: 'rtf_recent' }] },
  ];
}

function wallData(spec) {
  const h = view.statusHistory;
  const x = h.map((e) => e.wall_s);
  return [x].concat(spec.series.map((s) => h.map((e) => (e[s.key] === undefined ? null : e[s.key]))));
}

function makeWallChart(container, spec) {
  const div = document.createElement('div');
  div.className = 'plot wall';
  div.innerHTML = `<div class="title">${spec.title}</div>`;
  container.appendChild(div);
  const u = new uPlot({
    width: chartWidth(), height: 150, scales: { x: { time: false } },
    series: [{ label: 'wall [s]' }].concat(spec.series.map((s, i) => ({ label: s.label, stroke: COLORS[i], spanGaps: true, points: { show: false } }))),
    axes: [{}, { label: spec.ylabel, size: 60 }],
  }, wallData(spec), div);
  u.fdisimSpec = spec;
  view.charts.push(u);
  document.body.dataset.plots = String(view.charts.length);
}

// ---- summary and status ----------------------------------------------------------------------
function fmt(v, digits = 3) {
  if (v === null || v === undefined) return '–';
  if (typeof v === 'number') return Number.isInteger(v) ? String(v) : v.toPrecision(digits);
  if (typeof v === 'boolean') return v ? 'yes' : 'no';
  return String(v);
}

function summaryHtml(run, label) {
  const s = run.meta.summary;
  if (!s) return `<p>${label}${run.meta.name}: running (no summary yet)</p>`;
  let h = `<h3>${label}${s.scenario || run.meta.name}: verdict ${s.verdict}, ${fmt(s.steps)} steps, ` +
    `${fmt(s.sim_time_s)} s simulated, ${fmt(s.real_time_factor)}x real time, fingerprint ${s.fingerprint}</h3>`;
  if (s.error) h += `<p>error: ${s.error}</p>`;
  if (s.flight) {
    const f = s.flight;
    h += '<table class="scores"><tr><th>flight (after ' + fmt(f.after_s) + ' s)</th><th>max |altitude error| [m]</th><th>max |airspeed error| [m/s]</th><th>max |heading error| [deg]</th><th>max |bank| [deg]</th></tr>' +
      `<tr><td></td><td>${fmt(f.max_abs_altitude_error_m)}</td><td>${fmt(f.max_abs_airspeed_error_mps)}</td><td>${fmt(f.max_abs_heading_error_deg)}</td><td>${fmt(f.max_abs_bank_deg)}</td></tr></table>`;
  }
  if (s.diagnosis) {
    h += '<table class="scores"><tr><th>diagnoser</th><th>kind</th><th>false alarms</th><th>fault</th><th>detection delay [s]</th><th>isolation delay [s]</th><th>isolated as</th><th>correct</th></tr>';
    for (const [name, d] of Object.entries(s.diagnosis)) {
      const faults = d.faults && d.faults.length ? d.faults : [{}];
      for (const f of faults) {
        h += `<tr><td>${name}</td><td>${fmt(d.kind)}</td><td>${fmt(d.false_alarms)}</td><td>${f.target ? `${f.target} ${f.kind} ${fmt(f.start_s)}-${fmt(f.end_s)} s` : '–'}</td>` +
          `<td>${fmt(f.detection_delay_s)}</td><td>${fmt(f.isolation_delay_s)}</td><td>${fmt(f.isolated_as)}</td><td>${fmt(f.isolation_correct)}</td></tr>`;
      }
    }
    h += '</table>';
  }
  return h;
}

function showStatus(statuses) {
  const parts = [];
  statuses.forEach((st, r) => {
    const run = view.runs[r];
    if (!run) return;
    const label = view.runs.length > 1 ? `${'AB'[r]} ` : '';
    const total = st.total_steps !== undefined ? `/${st.total_steps}` : '';
    parts.push(`${label}${run.meta.name}: ${st.state}, step ${st.step}${total}` +
      (st.t_s !== undefined ? ` (${fmt(st.t_s, 4)} s)` : '') +
      (st.rtf_recent !== undefined ? `, ${fmt(st.rtf_recent)}x real time now` : '') +
      (st.rtf_overall !== undefined ? `, ${fmt(st.rtf_overall)}x overall` : ''));
  });
  document.getElementById('status').textContent = parts.join('  |  ');
  const st = statuses[0];
  if (st && st.members) {
    document.getElementById('members').innerHTML = 'members: ' + st.members.map((m) =>
      `<span class="${m === st.active ? 'active' : ''}" title="${m === st.active ? 'active diagnoser' : ''}">${m}</span>`).join('') +
      (st.mode ? ` (${st.mode})` : '');
  }
}

// ---- start and update ------------------------------------------------------------------------
function buildCharts() {
  const first = view.runs[0].meta;
  document.getElementById('title').textContent = 'fdisim: ' + view.runs.map((r) => r.meta.name).join(' vs ');
  document.title = document.getElementById('title').textContent;
  let summaries = '';
  view.runs.forEach((run, r) => { summaries += summaryHtml(run, view.runs.length > 1 ? `${'AB'[r]}: ` : ''); });
  document.getElementById('summary').innerHTML = summaries;
  if (!REPORT) for (const spec of coordinatorSpecs()) makeWallChart(document.getElementById('coordinator-plots'), spec);
  for (const spec of flightSpecs(first)) makeChart(document.getElementById('flight'), spec);
  for (const spec of surfaceSpecs(first)) makeChart(document.getElementById('surfaces'), spec);
  const dz = document.getElementById('diagnosers');
  for (const d of first.diagnosers) {
    const h = document.createElement('h3');
    h.textContent = `${d.name} (${d.kind})` + (d.targets && d.targets.length ? `: targets ${d.targets.map((t, i) => `${i} ${t}`).join(', ')}` : '');
    dz.appendChild(h);
    const box = document.createElement('div');
    box.className = 'plots';
    dz.appendChild(box);
    const t = view.runs[0].tables[`diagnosis_${d.name}.csv`];
    for (const spec of diagnoserSpecs(d, t && t.header)) makeChart(box, spec);
  }
}

function redraw() {
  for (const u of view.charts) {
    u.setData(u.fdisimSpec.wallTime ? wallData(u.fdisimSpec) : buildData(u.fdisimSpec), u.fdisimSpec.wallTime);
  }
  applyWindow();
  const t = view.runs[0].tables['aircraft_state.csv'];
  if (t && t.rows) document.body.dataset.lastStep = String(t.cols['step'][t.rows - 1]);
  document.body.dataset.updates = String(++view.updates);
}

let busy = false;
async function update(statuses) {
  if (busy) return;  // the previous update is still reading: skip this tick
  busy = true;
  try {
    if (statuses) {
      if (statuses[0]) view.statusHistory.push(statuses[0]);
      if (view.statusHistory.length > 4000) view.statusHistory.shift();
      showStatus(statuses);
      // Re-read the meta data once a run has its scenario or summary (written at the end).
      for (let r = 0; r < view.runs.length; ++r) {
        const st = statuses[r];
        const run = view.runs[r];
        if (st && st.state !== run.lastState && !['running', 'waiting'].includes(st.state)) {
          run.meta = await (await fetch(`api/run/${r}/meta`)).json();
          document.getElementById('summary').innerHTML = view.runs.map((x, i) => summaryHtml(x, view.runs.length > 1 ? `${'AB'[i]}: ` : '')).join('');
        }
        if (st) run.lastState = st.state;
      }
      document.body.dataset.state = statuses[0] ? statuses[0].state : 'unknown';
      const live = view.statusHistory.some((e) => e.state === 'running');
      document.getElementById('coordinator-plots').style.display = live ? '' : 'none';
    }
    await refreshData();
    redraw();
  } catch (e) {
    console.warn('update failed: ' + e);  // e.g. a read that timed out: the next tick retries
  } finally {
    busy = false;
  }
}

async function start() {
  if (REPORT) {
    view.runs = REPORT.runs.map((r, i) => ({ index: i, meta: r.meta, tables: {}, inline: r }));
    view.windowS = 0;
    document.getElementById('window').value = '0';
    document.getElementById('coordinator').style.display = 'none';
  } else {
    const list = await (await fetch('api/runs')).json();
    for (const r of list) {
      const meta = await (await fetch(`api/run/${r.index}/meta`)).json();
      view.runs.push({ index: r.index, meta, tables: {}, lastState: null });
    }
  }
  await refreshData();
  buildCharts();
  redraw();
  document.getElementById('window').addEventListener('change', (e) => {
    view.windowS = Number(e.target.value); view.follow = true; syncFollow(); applyWindow();
  });
  document.getElementById('follow').addEventListener('change', (e) => { view.follow = e.target.checked; applyWindow(); });
  if (REPORT) {
    document.body.dataset.state = 'report';
    document.getElementById('status').textContent = 'report (decimated for display: see docs/VIEW.md)';
    return;
  }
  const events = new EventSource('api/events');
  events.addEventListener('status', (e) => update(JSON.parse(e.data)));
  events.onerror = () => {
    // The browser tries again by itself; meanwhile the data shown stays.
    document.getElementById('status').textContent += '  (no server: the data shown stays)';
    if (document.body.dataset.state !== 'finished') document.body.dataset.state = 'disconnected';
  };
}

start().catch((e) => {
  document.body.dataset.state = 'error';
  document.getElementById('status').textContent = 'error: ' + e;
});
