// The dashboard page's own script (bench/runner/html_report.h): draws the data object that
// trajlab embedded in #dashboard-data with Plotly, which is inlined before this script.
// Charts are drawn when they come near the window (a page of a suite with many figures would
// otherwise wait for all of them before showing anything); window.dashboardReady is true when
// no drawing is under way, and window.dashboardReadyMs says when the first view was complete.
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('dashboard-data').textContent);
  const root = document.getElementById('dashboard');
  const sweeps = data.sweeps;
  const multi = sweeps.length > 1;
  const plotConfig = {displaylogo: false, responsive: false};
  const palette = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b',
                   '#e377c2', '#7f7f7f', '#bcbd22', '#17becf'];
  const waiting = new Map();  // chart div -> function drawing it (returns a promise)
  let drawingNow = 0, observedOnce = false;
  function settle() {
    if (drawingNow > 0 || !observedOnce) return;
    if (window.dashboardReadyMs === undefined) window.dashboardReadyMs = performance.now();
    window.dashboardReady = true;
  }
  function track(promise) {
    ++drawingNow;
    window.dashboardReady = false;
    return promise.then(() => { --drawingNow; settle(); },
                        (e) => { --drawingNow; console.error('dashboard: ' + e); });
  }
  const observer = new IntersectionObserver((entries) => {
    entries.forEach((entry) => {
      const job = waiting.get(entry.target);
      if (!entry.isIntersecting || !job) return;
      waiting.delete(entry.target);
      observer.unobserve(entry.target);
      track(job());
    });
    observedOnce = true;
    settle();
  }, {rootMargin: '400px'});
  function whenVisible(div, job) {
    waiting.set(div, job);
    observer.observe(div);
  }

  function el(tag, attrs, children) {
    const node = document.createElement(tag);
    Object.entries(attrs || {}).forEach(([k, v]) => {
      if (k === 'text') node.textContent = v; else node.setAttribute(k, v);
    });
    (children || []).forEach((c) => node.appendChild(c));
    return node;
  }
  function fmt(value, digits) {
    if (value === null || value === undefined || Number.isNaN(value)) return '—';
    if (typeof value !== 'number') return String(value);
    if (Number.isInteger(value) && Math.abs(value) < 1e6) return String(value);
    return Number(value.toPrecision(digits || 4)).toString();
  }
  function withUnit(title, unit) { return unit ? title + ' (' + unit + ')' : title; }
  function section(title, id) {
    const s = el('section', {id: id});
    s.appendChild(el('h2', {text: title}));
    root.appendChild(s);
    return s;
  }
  function chartDiv(parent, id, wide) {
    const div = el('div', {id: id, class: wide ? 'chart wide' : 'chart'});
    parent.appendChild(div);
    return div;
  }
  function draw(div, traces, layout) {
    const full = Object.assign({margin: {l: 60, r: 40, t: 40, b: 60}, font: {size: 11}}, layout);
    whenVisible(div, () => Plotly.newPlot(div, traces, full, plotConfig));
  }
  // Titles on the left and a vertical tool bar on the right, so that neither hides the other.
  function layoutOf(title, extra) {
    return Object.assign({title: {text: title, font: {size: 13}, x: 0.01, xanchor: 'left'},
                          modebar: {orientation: 'v'}}, extra);
  }
  function seriesName(sweep, variant) { return multi ? sweep.label + ': ' + variant : variant; }

  // A table whose columns sort on a click on their header (numbers as numbers, — last).
  function sortableTable(parent, id, columns, rows) {
    const table = el('table', {id: id, class: 'sortable'});
    const head = el('tr');
    columns.forEach((c, i) => {
      const th = el('th', {text: withUnit(c.title, c.unit), 'data-column': String(i)});
      th.addEventListener('click', () => sortBy(i));
      head.appendChild(th);
    });
    table.appendChild(el('thead', {}, [head]));
    const body = el('tbody');
    rows.forEach((r) => {
      const tr = el('tr');
      columns.forEach((c) => {
        const v = c.get(r);
        const td = el('td', {text: c.format ? c.format(v) : fmt(v)});
        td.dataset.value = v === null || v === undefined ? '' : String(v);
        td.dataset.numeric = typeof v === 'number' ? '1' : '0';
        tr.appendChild(td);
      });
      body.appendChild(tr);
    });
    table.appendChild(body);
    parent.appendChild(table);
    let sorted = -1, ascending = true;
    function sortBy(i) {
      ascending = sorted === i ? !ascending : true;
      sorted = i;
      const trs = Array.from(body.rows);
      const key = (tr) => tr.cells[i].dataset;
      trs.sort((a, b) => {
        const x = key(a), y = key(b);
        if (x.value === '' || y.value === '') return (x.value === '') - (y.value === '');
        const c = x.numeric === '1' && y.numeric === '1' ? Number(x.value) - Number(y.value)
                                                         : x.value.localeCompare(y.value);
        return ascending ? c : -c;
      });
      trs.forEach((tr) => body.appendChild(tr));
      table.dataset.sortedBy = String(i);
      table.dataset.sortedAscending = String(ascending);
    }
    return table;
  }

  // ---- header: what ran, where, when
  root.appendChild(el('h1', {text: document.title}));
  sweeps.forEach((s) => {
    const h = s.header;
    const rows = [['sweep', s.label + ' (' + s.dir + ')'], ['suite', h.suite],
                  ['trajlab', h.trajlab_version + ' (git ' + h.git_hash + ')'],
                  ['build', h.compiler + ', ' + h.build_type + (h.sanitized === 'true' ? ', asan+ubsan' : '')],
                  ['CPU', h.cpu_model + ' (' + h.hardware_threads + ' hardware threads)'],
                  ['host', h.hostname], ['runs ended', h.first_date + ' to ' + h.last_date],
                  ['rows', String(h.rows)]];
    const table = el('table', {class: 'header'});
    rows.forEach(([k, v]) => table.appendChild(el('tr', {}, [el('th', {text: k}), el('td', {text: v})])));
    root.appendChild(table);
    s.warnings.forEach((w) => root.appendChild(el('p', {class: 'warning', text: 'warning: ' + w})));
  });

  // ---- overview
  const overview = section('Overview', 'overview');
  overview.appendChild(el('p', {class: 'note', text:
      'Times over the successful runs: median and shifted geometric mean (shift ' +
      fmt(sweeps.length ? sweeps[0].time_shift_s * 1e3 : 1) + ' ms). Time vs best: ratio of the ' +
      'total time’s shifted geometric mean to the fastest variant’s. Cost vs best: geometric mean ' +
      'over the instances the variant solved of its snap energy over the lowest any variant reached. ' +
      'Click a column header to sort.'}));
  const overviewRows = [];
  sweeps.forEach((s) => s.overview.forEach((o) => overviewRows.push(Object.assign({sweep: s.label}, o))));
  const ms = (v) => (v === null ? null : v * 1e3);
  const columns = [];
  if (multi) columns.push({title: 'sweep', get: (r) => r.sweep});
  columns.push(
      {title: 'variant', get: (r) => r.variant}, {title: 'stages', get: (r) => r.types},
      {title: 'runs', get: (r) => r.runs}, {title: 'successes', get: (r) => r.successes},
      {title: 'success', unit: '%', get: (r) => 100 * r.success_rate, format: (v) => fmt(v, 3)},
      {title: 'total median', unit: 'ms', get: (r) => ms(r.total_median_s)},
      {title: 'total sgm', unit: 'ms', get: (r) => ms(r.total_sgm_s)},
      {title: 'time vs best', unit: '×', get: (r) => r.time_relative, format: (v) => fmt(v, 3)},
      {title: 'snap energy median', unit: 'm²/s⁷', get: (r) => r.snap_energy_median},
      {title: 'cost vs best', unit: '×', get: (r) => r.cost_relative, format: (v) => fmt(v, 3)},
      {title: 'duration median', unit: 's', get: (r) => r.duration_median_s},
      {title: 'QP iterations median', get: (r) => r.qp_iterations_median},
      {title: 'most frequent failure', get: (r) => (r.common_failure_count > 0
          ? '(' + r.common_failure_count + '×) ' + r.common_failure.slice(0, 160) : '')});
  sortableTable(overview, 'overview-table', columns, overviewRows);

  const violationFigures = data.figures.filter((f) => !f.successes_only);
  overview.appendChild(el('h3', {text: 'Worst violations (every run with a trajectory)'}));
  const worstColumns = multi ? [{title: 'sweep', get: (r) => r.sweep}] : [];
  worstColumns.push({title: 'variant', get: (r) => r.variant});
  violationFigures.forEach((f) => {
    const key = f.key.replace('metrics.', '');
    worstColumns.push({title: (key === 'min_clearance_m' ? 'min ' : 'max ') + f.title, unit: f.unit,
                       get: (r) => r.worst[key]});
  });
  worstColumns.push({title: 'max QP r_p', get: (r) => r.worst.qp_primal_residual},
                    {title: 'max QP r_d', get: (r) => r.worst.qp_dual_residual});
  sortableTable(overview, 'violations-table', worstColumns, overviewRows);

  // ---- distributions: one box per (sweep, variant), boxes of one variant side by side
  const distributions = section('Distributions per variant', 'distributions');
  distributions.appendChild(el('p', {class: 'note', text:
      'Boxes: quartiles and median; whiskers: the most extreme values within 1.5 IQR of the ' +
      'quartiles. Times and costs over the successful runs, violations over every run with a ' +
      'trajectory. Logarithmic axes where the values span more than two decades. Drag to zoom, ' +
      'double-click to reset.'}));
  const grid = el('div', {class: 'charts'});
  distributions.appendChild(grid);
  const allZero = [];
  data.figures.forEach((f, index) => {
    const isTime = f.unit === 's' && f.key.endsWith('time_s');
    const scale = isTime ? 1e3 : 1;
    const unit = isTime ? 'ms' : f.unit;
    const traces = [];
    let low = Infinity, high = -Infinity;
    sweeps.forEach((s, si) => {
      const boxes = s.distributions[f.key] || {};
      const names = Object.keys(boxes).filter((v) => boxes[v].n > 0);
      if (!names.length) return;
      const get = (k) => names.map((v) => boxes[v][k] * scale);
      names.forEach((v) => { low = Math.min(low, boxes[v].min * scale); high = Math.max(high, boxes[v].max * scale); });
      traces.push({type: 'box', name: s.label, x: names, q1: get('q1'), median: get('median'),
                   q3: get('q3'), lowerfence: get('lower_whisker'), upperfence: get('upper_whisker'),
                   marker: {color: palette[si % palette.length]}, boxpoints: false,
                   hovertext: names.map((v) => 'n = ' + boxes[v].n + ', min ' + fmt(boxes[v].min * scale) +
                                                ', max ' + fmt(boxes[v].max * scale))});
    });
    if (!traces.length) return;
    if (low === 0 && high === 0) {
      allZero.push(f.title);
      return;
    }
    const log = low > 0 && high / low > 100;
    draw(chartDiv(grid, 'dist-' + index), traces, layoutOf(withUnit(f.title, unit), {
      boxmode: 'group', showlegend: multi, legend: {orientation: 'h', x: 0, y: -0.2}, xaxis: {automargin: true},
      yaxis: {type: log ? 'log' : 'linear', title: {text: unit}, dtick: log ? 'D2' : undefined}}));
  });
  if (allZero.length) {
    distributions.appendChild(el('p', {class: 'note', text: 'Zero in every run (not drawn): ' +
                                                             allZero.join(', ') + '.'}));
  }

  // ---- statuses and the performance profile
  const outcomes = section('Success, statuses and performance profile', 'outcomes');
  const outcomeGrid = el('div', {class: 'charts'});
  outcomes.appendChild(outcomeGrid);
  const statusNames = [];
  sweeps.forEach((s) => Object.values(s.statuses).forEach((m) => Object.keys(m).forEach((k) => {
    if (!statusNames.includes(k)) statusNames.push(k);
  })));
  const categories = [];
  sweeps.forEach((s) => Object.keys(s.statuses).forEach((v) => categories.push([s, v])));
  if (categories.length) {
    draw(chartDiv(outcomeGrid, 'statuses'), statusNames.map((name, i) => ({
      type: 'bar', name: name, x: categories.map(([s, v]) => seriesName(s, v)),
      y: categories.map(([s, v]) => s.statuses[v][name] || 0),
      marker: {color: name === 'success' ? '#2ca02c' : palette[(i + 3) % palette.length]}})),
    layoutOf('runs per status', {barmode: 'stack', yaxis: {title: {text: 'runs'}}, xaxis: {automargin: true}}));
  }
  const profileTraces = [];
  let tauEnd = 1;
  sweeps.forEach((s) => s.profile.forEach((p) => { if (p.tau.length) tauEnd = Math.max(tauEnd, p.tau[p.tau.length - 1]); }));
  tauEnd *= 1.5;
  sweeps.forEach((s, si) => s.profile.forEach((p, vi) => {
    const tau = [1].concat(p.tau, [tauEnd]);
    const first = p.tau.length && p.tau[0] <= 1 ? p.fraction[0] : 0;
    const fraction = [first].concat(p.fraction, [p.fraction.length ? p.fraction[p.fraction.length - 1] : 0]);
    profileTraces.push({type: 'scatter', mode: 'lines', line: {shape: 'hv', dash: si ? 'dash' : 'solid',
                        color: palette[vi % palette.length]},
                        name: seriesName(s, p.variant), x: tau, y: fraction});
  }));
  if (profileTraces.length) {
    draw(chartDiv(outcomeGrid, 'profile', true), profileTraces, layoutOf(
      'performance profile (Dolan–Moré): share of instances solved within τ × the best variant’s total time',
      {xaxis: {type: 'log', title: {text: 'τ (ratio to the best time)'}},
       yaxis: {range: [0, 1.05], title: {text: 'fraction of instances'}}}));
    outcomes.appendChild(el('p', {class: 'note', text: 'Instances: ' + sweeps.map((s) =>
        s.label + ' ' + s.profile_instances).join(', ') + ' (map, query, repeat) that at least one ' +
        'variant solved. A curve that ends below 1 did not solve them all.'}));
  }

  // ---- drill-down of one (map, query)
  const drill = section('Drill-down: one query', 'drilldown');
  const instances = data.drilldown.instances;
  if (data.drilldown.sweeps_without_trajectories.length) {
    drill.appendChild(el('p', {class: 'note', text: 'No saved trajectories in ' +
        data.drilldown.sweeps_without_trajectories.join(', ') + ' (run trajlab bench with ' +
        '--save-trajectories).'}));
  }
  if (instances.length) {
    const select = el('select', {id: 'drill-select'});
    instances.forEach((inst, i) => select.appendChild(el('option', {value: String(i), text: inst.instance})));
    drill.appendChild(el('p', {}, [el('span', {text: 'query: '}), select]));
    const drillGrid = el('div', {class: 'charts'});
    drill.appendChild(drillGrid);
    const mapDiv = chartDiv(drillGrid, 'drill-map', true);
    mapDiv.style.height = '620px';
    mapDiv.style.width = '620px';
    const profiles = el('div', {class: 'column'});
    drillGrid.appendChild(profiles);
    const speedDiv = chartDiv(profiles, 'drill-speed');
    const accelerationDiv = chartDiv(profiles, 'drill-acceleration');
    const showInstance = (i) => {
      const inst = instances[i];
      const map = data.drilldown.maps[inst.map];
      const traces = [];
      const shapes = [];
      if (map) {
        const z = [];
        let row = [], blocked = false;
        map.blocked_runs.forEach((n) => {
          for (let k = 0; k < n; ++k) {
            row.push(blocked ? 1 : 0);
            if (row.length === map.width) { z.push(row); row = []; }
          }
          blocked = !blocked;
        });
        traces.push({type: 'heatmap', z: z, x0: map.origin[0] + map.resolution / 2, dx: map.resolution,
                     y0: map.origin[1] + map.resolution / 2, dy: map.resolution, showscale: false,
                     colorscale: [[0, '#ffffff'], [1, '#555555']], hoverinfo: 'skip', name: 'map'});
      }
      const seenPaths = new Set();
      inst.runs.forEach((r, k) => {
        const colour = palette[k % palette.length];
        r.boxes.forEach((b) => shapes.push({type: 'rect', x0: b[0], y0: b[1], x1: b[2], y1: b[3],
                                            line: {color: colour, width: 1}, opacity: 0.35}));
        const key = JSON.stringify(r.path);
        if (r.path.length && !seenPaths.has(key)) {
          seenPaths.add(key);
          traces.push({type: 'scatter', mode: 'lines+markers', name: 'path (' + seriesName({label: r.sweep}, r.variant) + ')',
                       x: r.path.map((p) => p[0]), y: r.path.map((p) => p[1]), meta: 'path',
                       line: {color: '#999999', dash: 'dot', width: 1}, marker: {size: 4}});
        }
      });
      inst.runs.forEach((r, k) => {
        if (!r.xy.length) return;
        traces.push({type: 'scatter', mode: 'lines', name: seriesName({label: r.sweep}, r.variant) +
                     (r.status === 'success' ? '' : ' (' + r.status + ')'), meta: 'trajectory',
                     x: r.xy.map((p) => p[0]), y: r.xy.map((p) => p[1]),
                     line: {color: palette[k % palette.length], width: 2}});
      });
      const profile = (field, limitField, title, unit) => {
        const lines = inst.runs.filter((r) => r.xy.length).map((r) => {
          const k = inst.runs.indexOf(r);
          const t = r[field].map((_, j) => r.duration_s * j / (r[field].length - 1));
          return {type: 'scatter', mode: 'lines', name: seriesName({label: r.sweep}, r.variant), x: t,
                  y: r[field], meta: 'trajectory', line: {color: palette[k % palette.length]}};
        });
        const limits = Array.from(new Set(inst.runs.map((r) => r[limitField])));
        let end = 0;
        inst.runs.forEach((r) => { end = Math.max(end, r.duration_s); });
        limits.forEach((v) => lines.push({type: 'scatter', mode: 'lines', name: 'limit ' + fmt(v) + ' ' + unit,
                                          x: [0, end], y: [v, v], meta: 'limit',
                                          line: {color: '#d62728', dash: 'dash', width: 1}}));
        return [lines, layoutOf(title, {xaxis: {title: {text: 't (s)'}}, yaxis: {title: {text: unit}},
                                        showlegend: false})];
      };
      const [speedLines, speedLayout] = profile('speed', 'v_max', 'speed: max(|vₓ|, |v_y|) against v_max', 'm/s');
      const [accelerationLines, accelerationLayout] =
          profile('acceleration', 'a_max', 'acceleration: max(|aₓ|, |a_y|) against a_max', 'm/s²');
      return Promise.all([
        Plotly.react(mapDiv, traces, layoutOf(inst.instance + ': map, path, corridor boxes, trajectories', {
          shapes: shapes, margin: {l: 50, r: 40, t: 40, b: 40}, font: {size: 11},
          xaxis: {title: {text: 'x (m)'}, constrain: 'domain'}, yaxis: {title: {text: 'y (m)'}, scaleanchor: 'x'},
          legend: {orientation: 'h', y: -0.14}}), plotConfig),
        Plotly.react(speedDiv, speedLines, speedLayout, plotConfig),
        Plotly.react(accelerationDiv, accelerationLines, accelerationLayout, plotConfig)]);
    };
    select.addEventListener('change', () => {
      track(showInstance(Number(select.value)));
    });
    whenVisible(mapDiv, () => showInstance(0));
  } else {
    drill.appendChild(el('p', {class: 'note', text: 'No instance with saved trajectories.'}));
  }

  // ---- comparisons of sweeps: per-run ratios, matched by run id
  if (data.comparisons.length) {
    const compare = section('Comparison of sweeps (ratios other / base, matched by run id)', 'comparison');
    data.comparisons.forEach((c, ci) => {
      compare.appendChild(el('h3', {text: c.other + ' against ' + c.base}));
      compare.appendChild(el('p', {text: c.matched + ' run(s) in both; ' + c.only_in_base_count +
          ' only in ' + c.base + '; ' + c.only_in_other_count + ' only in ' + c.other + '.'}));
      sortableTable(compare, 'compare-variants-' + ci, [
        {title: 'variant', get: (r) => r.variant},
        {title: 'time ratio, geometric mean', unit: '×', get: (r) => r.time_ratio, format: (v) => fmt(v, 3)}],
      c.variants);
      compare.appendChild(el('p', {class: 'note', text: 'Runs (' + c.runs.length + ' of ' + c.matched +
          ' listed, the largest time ratio first; ratios only where both succeeded):'}));
      sortableTable(compare, 'compare-runs-' + ci, [
        {title: 'run id', get: (r) => r.run_id},
        {title: c.base + ' status', get: (r) => r.base_status},
        {title: c.other + ' status', get: (r) => r.other_status},
        {title: 'total time ratio', unit: '×', get: (r) => r.time_ratio, format: (v) => fmt(v, 3)},
        {title: 'snap energy ratio', unit: '×', get: (r) => r.snap_ratio, format: (v) => fmt(v, 3)}], c.runs);
      [[c.base, c.only_in_base, c.only_in_base_count], [c.other, c.only_in_other, c.only_in_other_count]]
          .forEach(([label, ids, count]) => {
            if (!count) return;
            compare.appendChild(el('p', {class: 'only-in', text: 'only in ' + label + ' (' + count + '): ' +
                ids.join(', ') + (ids.length < count ? ', …' : '')}));
          });
    });
  }

  if (waiting.size === 0) {  // nothing to draw: the observer will never report
    observedOnce = true;
    settle();
  }
})();
