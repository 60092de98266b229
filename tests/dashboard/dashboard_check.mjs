// Drives the dashboard of a running duloc-monitor in headless Chromium (Debian's
// /usr/bin/chromium, through playwright-core) and checks what the page shows: the vehicle count,
// each named vehicle's state, the named active alerts, a live stream and a canvas that is not
// blank. Saves a screenshot. Exit 0 when every check passed, 1 (with the reason) otherwise.
//   node dashboard_check.mjs --url http://127.0.0.1:PORT/ --screenshot out.png
//        --vehicles 6 --state IGV01=TRACKING --state IGV02=OFFLINE --alert OFFLINE/IGV02
import { chromium } from 'playwright-core';

function parseArgs(argv) {
  const args = { states: [], alerts: [], timeoutMs: 30000, vehicles: null };
  for (let i = 0; i < argv.length; i += 2) {
    const [key, value] = [argv[i], argv[i + 1]];
    if (key === '--url') args.url = value;
    else if (key === '--screenshot') args.screenshot = value;
    else if (key === '--vehicles') args.vehicles = Number(value);
    else if (key === '--state') args.states.push(value.split('='));
    else if (key === '--alert') args.alerts.push(value);
    else if (key === '--timeout') args.timeoutMs = Number(value) * 1000;
    else if (key === '--domain') continue;  // the test driver gives every child its domain
    else throw new Error(`unknown option ${key}`);
  }
  if (!args.url) throw new Error('--url is required');
  return args;
}

/** Pixels of the canvas that are not the background, and the distinct colours among them. */
async function canvasInk(page) {
  return page.evaluate(() => {
    const canvas = document.getElementById('port-canvas');
    const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
    let ink = 0;
    const colours = new Set();
    for (let i = 0; i < data.length; i += 4) {
      if (data[i + 3] === 0) continue;
      ++ink;
      if (colours.size < 64) colours.add(`${data[i]},${data[i + 1]},${data[i + 2]}`);
    }
    return { ink, colours: colours.size, pixels: canvas.width * canvas.height };
  });
}

async function check(page, args) {
  const wait = (selector, what) =>
    page.waitForSelector(selector, { timeout: args.timeoutMs, state: 'attached' }).catch(() => {
      throw new Error(`${what} not shown within ${args.timeoutMs / 1000} s (${selector})`);
    });
  await page.goto(args.url);
  await wait('#stream-status[data-connected="true"]', 'live stream');
  if (args.vehicles !== null) {
    await wait(`#vehicle-count[data-count="${args.vehicles}"]`, `${args.vehicles} vehicles`);
    await wait(`#port-canvas[data-drawn-vehicles="${args.vehicles}"]`, 'vehicles on the canvas');
  }
  for (const [id, state] of args.states) {
    await wait(`tr.vehicle-row[data-vehicle-id="${id}"][data-state="${state}"]`, `${id} ${state}`);
  }
  for (const id of args.alerts) {
    await wait(`tr.alert-row[data-alert-id="${id}"][data-active="true"]`, `alert ${id}`);
  }
  const ink = await canvasInk(page);
  if (ink.ink < 0.05 * ink.pixels || ink.colours < 4) {
    throw new Error(`canvas looks blank: ${ink.ink} of ${ink.pixels} pixels drawn, ` +
                    `${ink.colours} colours`);
  }
  const rows = await page.$$eval('tr.alert-row', (r) => r.map((row) => row.dataset.alertId));
  return { ink, alert_rows: rows };
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const browser = await chromium.launch({
    executablePath: process.env.DULOC_CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu'],
  });
  const page = await browser.newPage({ viewport: { width: 1400, height: 800 } });
  const errors = [];
  page.on('pageerror', (error) => errors.push(error.message));
  try {
    const result = await check(page, args);
    if (errors.length > 0) throw new Error(`page errors: ${errors.join('; ')}`);
    console.log(JSON.stringify({ ok: true, ...result }));
  } finally {
    if (args.screenshot) await page.screenshot({ path: args.screenshot, fullPage: true });
    await browser.close();
  }
}

main().catch((error) => {
  console.error(`dashboard_check: ${error.message}`);
  process.exit(1);
});
