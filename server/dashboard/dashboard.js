// The DuLoc Fleet dashboard: draws the port (tile grid coloured by staleness, each vehicle as an
// oriented 15 m x 3 m rectangle coloured by state), the alert list and each vehicle's health
// plot, from the monitor's Server-Sent Events stream (/api/stream); polls /api/* when the
// stream is unavailable. No framework, no build step.
'use strict';

const VEHICLE_LENGTH_M = 15.0;
const VEHICLE_WIDTH_M = 3.0;
const STATE_COLOURS = {
  TRACKING: '#3fbf5f', DEGRADED: '#e0b030', CV_FALLBACK: '#a070e0',
  INITIALIZING: '#4a90e0', LOST: '#e04040', UNKNOWN: '#a0a0a0',
};
const OFFLINE_COLOUR = '#707880';
const PLOT_OFFSET_MAX_M = 1.0;  // the health plot's offset axis: 0..1 m

/** World bounds [m] of the tiles, or of the vehicles when no manifest arrived yet. */
function worldBounds(tiles, vehicles) {
  const b = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  const grow = (x0, y0, x1, y1) => {
    b.minX = Math.min(b.minX, x0); b.minY = Math.min(b.minY, y0);
    b.maxX = Math.max(b.maxX, x1); b.maxY = Math.max(b.maxY, y1);
  };
  for (const t of tiles) grow(t.min_x_m, t.min_y_m, t.max_x_m, t.max_y_m);
  for (const v of vehicles) if (v.has_pose) grow(v.x_m - 20, v.y_m - 20, v.x_m + 20, v.y_m + 20);
  if (!isFinite(b.minX)) return { minX: 0, minY: 0, maxX: 100, maxY: 100 };
  return b;
}

/** Map frame (x east, y north) to canvas pixels, uniform scale, 20 px margin. */
function makeView(canvas, bounds) {
  const margin = 20;
  const sx = (canvas.width - 2 * margin) / Math.max(bounds.maxX - bounds.minX, 1);
  const sy = (canvas.height - 2 * margin) / Math.max(bounds.maxY - bounds.minY, 1);
  const scale = Math.min(sx, sy);
  return {
    scale,
    x: (xm) => margin + (xm - bounds.minX) * scale,
    y: (ym) => canvas.height - margin - (ym - bounds.minY) * scale,
  };
}

function tileColour(t) {
  if (t.stale) return '#8a2a2a';
  if (t.vehicles_outdated > 0) return '#7a6a20';
  const share = Math.min(1, t.stale_share / 0.3);  // evidence below the raise threshold
  const r = Math.round(40 + 80 * share), g = Math.round(60 - 10 * share), b = 70;
  return `rgb(${r},${g},${b})`;
}

function drawTiles(ctx, view, tiles) {
  for (const t of tiles) {
    const x0 = view.x(t.min_x_m), y1 = view.y(t.max_y_m);
    const w = (t.max_x_m - t.min_x_m) * view.scale, h = (t.max_y_m - t.min_y_m) * view.scale;
    ctx.fillStyle = tileColour(t);
    ctx.fillRect(x0, y1, w, h);
    ctx.strokeStyle = '#2b3640';
    ctx.strokeRect(x0, y1, w, h);
    if (w > 70) {
      ctx.fillStyle = '#8894a0';
      ctx.font = '10px sans-serif';
      ctx.fillText(`${t.name} v${t.version}`, x0 + 3, y1 + 12);
    }
  }
}

function drawVehicle(ctx, view, v) {
  const colour = v.online ? (STATE_COLOURS[v.state] || STATE_COLOURS.UNKNOWN) : OFFLINE_COLOUR;
  const length = Math.max(VEHICLE_LENGTH_M * view.scale, 8);
  const width = Math.max(VEHICLE_WIDTH_M * view.scale, 3);
  ctx.save();
  ctx.translate(view.x(v.x_m), view.y(v.y_m));
  ctx.rotate(-v.yaw_rad);  // canvas y points down
  ctx.fillStyle = colour;
  ctx.fillRect(-length / 2, -width / 2, length, width);
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(length / 2 - 2, -width / 2, 2, width);  // the front
  if (v.alerts.length > 0) {
    ctx.strokeStyle = '#ff4040';
    ctx.lineWidth = 2;
    ctx.strokeRect(-length / 2 - 2, -width / 2 - 2, length + 4, width + 4);
  }
  ctx.restore();
  ctx.fillStyle = '#dde3ea';
  ctx.font = '11px sans-serif';
  ctx.fillText(v.vehicle_id, view.x(v.x_m) + 6, view.y(v.y_m) - 6);
}

function drawPort(fleet, tiles) {
  const canvas = document.getElementById('port-canvas');
  const ctx = canvas.getContext('2d');
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const view = makeView(canvas, worldBounds(tiles.tiles, fleet.vehicles));
  drawTiles(ctx, view, tiles.tiles);
  let drawn = 0;
  for (const v of fleet.vehicles) {
    if (!v.has_pose) continue;
    drawVehicle(ctx, view, v);
    ++drawn;
  }
  canvas.dataset.drawnVehicles = String(drawn);
  canvas.dataset.drawnTiles = String(tiles.tiles.length);
}

function timeText(ms) {
  return ms > 0 ? new Date(ms).toISOString().substring(11, 23) : '';
}

function cell(row, text, cls) {
  const td = row.insertCell();
  td.textContent = text;
  if (cls) td.className = cls;
  return td;
}

function renderAlerts(alerts) {
  const body = document.querySelector('#alert-list tbody');
  body.replaceChildren();
  for (const a of [...alerts.active, ...alerts.recent_cleared]) {
    const row = body.insertRow();
    row.className = 'alert-row';
    row.dataset.alertId = a.alert_id;
    row.dataset.kind = a.kind;
    row.dataset.active = String(a.active);
    row.title = a.message;
    cell(row, a.alert_id);
    cell(row, a.value.toFixed(2));
    cell(row, timeText(a.raised_ms));
    cell(row, timeText(a.cleared_ms));
  }
}

function drawHealthPlot(canvas, history) {
  const ctx = canvas.getContext('2d');
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const t = history.t_ms;
  if (t.length < 2) return;
  const t0 = t[0], span = Math.max(t[t.length - 1] - t0, 1);
  const line = (values, max, colour) => {
    ctx.strokeStyle = colour;
    ctx.beginPath();
    values.forEach((value, i) => {
      const x = ((t[i] - t0) / span) * (canvas.width - 2) + 1;
      const y = canvas.height - 1 - Math.min(value / max, 1) * (canvas.height - 2);
      if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    });
    ctx.stroke();
  };
  line(history.prior_inlier_ratio, 1.0, '#4a90e0');
  line(history.map_check_offset_m, PLOT_OFFSET_MAX_M, '#ff7070');
}

function renderVehicles(fleet) {
  const body = document.querySelector('#vehicle-list tbody');
  body.replaceChildren();
  for (const v of fleet.vehicles) {
    const row = body.insertRow();
    row.className = 'vehicle-row';
    row.dataset.vehicleId = v.vehicle_id;
    row.dataset.state = v.online ? v.state : 'OFFLINE';
    row.dataset.online = String(v.online);
    row.dataset.alerts = v.alerts.join(' ');
    cell(row, v.vehicle_id);
    const state = cell(row, v.online ? v.state : 'OFFLINE', 'state');
    state.dataset.state = v.online ? v.state : 'OFFLINE';
    const plotCell = row.insertCell();
    const plot = document.createElement('canvas');
    plot.className = 'health-plot';
    plot.width = 160;
    plot.height = 32;
    plotCell.appendChild(plot);
    drawHealthPlot(plot, v.history);
    cell(row, v.health ? v.health.position_sigma_m.toFixed(2) : '-');
  }
}

function setCount(id, value) {
  const el = document.getElementById(id);
  el.textContent = String(value);
  el.dataset.count = String(value);
}

function render(snapshot) {
  const { fleet, alerts, tiles } = snapshot;
  setCount('vehicle-count', fleet.vehicle_count);
  setCount('online-count', fleet.vehicles_online);
  setCount('alert-count', alerts.active.length);
  document.getElementById('manifest-version').textContent =
      tiles.map_id ? `${tiles.map_id} v${tiles.manifest_version}` : '-';
  drawPort(fleet, tiles);
  renderAlerts(alerts);
  renderVehicles(fleet);
}

function setConnected(connected, text) {
  const status = document.getElementById('stream-status');
  status.dataset.connected = String(connected);
  status.textContent = text;
}

async function pollOnce() {
  const get = async (path) => (await fetch(path, { cache: 'no-store' })).json();
  const [fleet, alerts, tiles] = await Promise.all(
      [get('/api/fleet'), get('/api/alerts'), get('/api/tiles')]);
  render({ fleet, alerts, tiles });
}

function start() {
  let polling = null;
  const source = new EventSource('/api/stream');
  source.addEventListener('snapshot', (event) => {
    if (polling) { clearInterval(polling); polling = null; }
    setConnected(true, 'live');
    render(JSON.parse(event.data));
  });
  source.onerror = () => {
    setConnected(false, 'stream lost: polling');
    if (!polling) polling = setInterval(() => pollOnce().catch(() => {}), 1000);
  };
}

start();
