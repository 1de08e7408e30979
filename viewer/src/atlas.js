// The atlas page (src/report/atlas_page.cpp): a table of every type and one panel showing the
// chosen one — the 3D view (viewer.js's `show`), its figures, its contact map and its curvature
// along the curve, drawn here as SVG from the positions the page embeds.

const SVG = 'http://www.w3.org/2000/svg';
const W = 340;
const H = 300;
const M = { left: 46, right: 10, top: 24, bottom: 40 };

function esc(text) {
  return String(text).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
}

// Axes with tick labels on both: x and y ticks as [value, label] in data units mapped by sx, sy.
function axes(sx, sy, xTicks, yTicks, xLabel, yLabel, title) {
  let out = `<text x="${W / 2}" y="14" text-anchor="middle" font-size="12">${esc(title)}</text>`;
  const x0 = M.left;
  const y0 = H - M.bottom;
  out += `<line x1="${x0}" y1="${y0}" x2="${W - M.right}" y2="${y0}" stroke="#333"/>`;
  out += `<line x1="${x0}" y1="${M.top}" x2="${x0}" y2="${y0}" stroke="#333"/>`;
  for (const [v, label] of xTicks) {
    const x = sx(v);
    out += `<line x1="${x}" y1="${y0}" x2="${x}" y2="${y0 + 4}" stroke="#333"/>`;
    out += `<text class="tick x" x="${x}" y="${y0 + 15}" text-anchor="middle" font-size="10">${label}</text>`;
  }
  for (const [v, label] of yTicks) {
    const y = sy(v);
    out += `<line x1="${x0 - 4}" y1="${y}" x2="${x0}" y2="${y}" stroke="#333"/>`;
    out += `<text class="tick y" x="${x0 - 6}" y="${y + 3}" text-anchor="end" font-size="10">${label}</text>`;
  }
  out += `<text x="${(x0 + W - M.right) / 2}" y="${H - 6}" text-anchor="middle" font-size="11">${esc(xLabel)}</text>`;
  out += `<text transform="translate(12 ${(M.top + y0) / 2}) rotate(-90)" text-anchor="middle" font-size="11">${esc(yLabel)}</text>`;
  return out;
}

const QUARTERS = [0, 0.25, 0.5, 0.75, 1].map((v) => [v, String(v)]);

// Struts at (s, t) and (t, s), kinks on the diagonal, components as shaded bands (Fig. 11).
function contactMap(contacts, name) {
  const size = Math.min(W - M.left - M.right, H - M.top - M.bottom);
  const sx = (v) => M.left + v * size;
  const sy = (v) => H - M.bottom - v * size;
  let body = '';
  contacts.components.forEach(([a, b], i) => {
    if (i % 2 === 1) body += `<rect x="${sx(a)}" y="${sy(b)}" width="${(b - a) * size}" height="${(b - a) * size}" fill="#eef2f7"/>`;
  });
  for (const [s, t] of contacts.struts) {
    body += `<circle class="strut" cx="${sx(s).toFixed(1)}" cy="${sy(t).toFixed(1)}" r="1.6" fill="#c0392b"/>`;
    body += `<circle class="strut" cx="${sx(t).toFixed(1)}" cy="${sy(s).toFixed(1)}" r="1.6" fill="#c0392b"/>`;
  }
  for (const k of contacts.kinks) body += `<circle class="kink" cx="${sx(k).toFixed(1)}" cy="${sy(k).toFixed(1)}" r="2" fill="#2e86c1"/>`;
  const title = `${name}: ${contacts.struts.length} struts, ${contacts.kinks.length} kinks`;
  return `<svg xmlns="${SVG}" viewBox="0 0 ${W} ${H}" class="contact-map">${body}${axes(sx, sy, QUARTERS, QUARTERS, 'arc length s / L', 'arc length t / L', title)}</svg>`;
}

// thickness / MinRad (the viewer's curvature values) against arc length / L.
function curvaturePlot(viewer, name) {
  const xs = [];
  const ys = [];
  let total = 0;
  const lengths = viewer.curve.components.map((c) => {
    const p = c.points;
    const n = p.length / 3;
    const s = [0];
    for (let i = 1; i <= n; ++i) {
      const a = 3 * (i - 1);
      const b = 3 * (i % n);
      s.push(s[i - 1] + Math.hypot(p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]));
    }
    total += s[n];
    return s;
  });
  let offset = 0;
  viewer.curve.components.forEach((c, k) => {
    const values = viewer.curve.curvature[k];
    const s = lengths[k];
    for (let i = 0; i < values.length; ++i) {
      xs.push((offset + s[i]) / total);
      ys.push(values[i]);
    }
    xs.push(NaN);
    ys.push(NaN);
    offset += s[s.length - 1];
  });
  const top = Math.max(1, ...ys.filter(Number.isFinite));
  const sx = (v) => M.left + v * (W - M.left - M.right);
  const sy = (v) => H - M.bottom - (v / top) * (H - M.top - M.bottom);
  let path = '';
  let pen = 'M';
  for (let i = 0; i < xs.length; ++i) {
    if (!Number.isFinite(xs[i])) {
      pen = 'M';
      continue;
    }
    path += `${pen}${sx(xs[i]).toFixed(1)},${sy(ys[i]).toFixed(1)}`;
    pen = 'L';
  }
  const yTicks = [0, top / 2, top].map((v) => [v, v.toFixed(2)]);
  const body = `<line x1="${sx(0)}" y1="${sy(1)}" x2="${sx(1)}" y2="${sy(1)}" stroke="#999" stroke-dasharray="4 3"/>` +
    `<path d="${path}" fill="none" stroke="#1f618d" stroke-width="1.2"/>`;
  return `<svg xmlns="${SVG}" viewBox="0 0 ${W} ${H}" class="curvature">${body}${axes(sx, sy, QUARTERS, yTicks, 'arc length / L', 'thickness / MinRad', `${name}: curvature along the curve`)}</svg>`;
}

export function initAtlas(show) {
  const source = document.getElementById('taut-atlas');
  if (!source) return;
  const panels = JSON.parse(source.textContent);
  const table = document.getElementById('taut-atlas-table');
  const rows = table ? Array.from(table.querySelectorAll('tr[data-index]')) : [];
  function choose(index) {
    const panel = panels[index];
    if (!panel) return;
    show(panel.viewer);
    document.getElementById('taut-atlas-title').textContent = panel.name;
    document.getElementById('taut-atlas-figures').innerHTML = panel.figures
      .map(([k, v]) => `<div><dt>${esc(k)}</dt><dd>${esc(v)}</dd></div>`).join('');
    document.getElementById('taut-atlas-contacts').innerHTML = contactMap(panel.contacts, panel.name);
    document.getElementById('taut-atlas-curvature').innerHTML = curvaturePlot(panel.viewer, panel.name);
    for (const r of rows) r.classList.toggle('chosen', Number(r.dataset.index) === index);
    document.body.dataset.atlasChosen = panel.name;
  }
  if (table) {
    table.addEventListener('click', (event) => {
      const row = event.target.closest('tr[data-index]');
      if (!row) return;
      const index = Number(row.dataset.index);
      history.replaceState(null, '', `#${encodeURIComponent(panels[index].name)}`);
      choose(index);
    });
  }
  const wanted = decodeURIComponent(location.hash.slice(1));
  const start = panels.findIndex((p) => p.name === wanted);
  choose(start >= 0 ? start : 0);
  document.body.dataset.atlas = 'ready';
}
