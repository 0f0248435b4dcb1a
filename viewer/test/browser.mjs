// The page of `eldyn view` in a real browser: Debian's Chromium, headless, driven by
// Playwright (playwright-core, no downloaded browser). For the UR5 with its meshes, an MJCF, a
// DH table and runs: the page loads from file:// with no console error and no request other
// than file:, data: or blob:; the 3-D view is not blank (pixel statistics); for a run the time
// slider at a sample's t gives that sample's q of the CSV (1e-9). Screenshots go into OUT_DIR.
// The Panda's 10 s run at 1 kHz: its page's size (asserted < 10 MB) and load time (printed).
// Usage: node browser.mjs ELDYN TEST_DATA_DIR MODELS_DIR OUT_DIR [CHROMIUM]
// Exit code 0: passed; 1: failed; 77: skipped (no Chromium or no playwright-core).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [eldyn, dataDir, modelsDir, outDir, chromiumPath = '/usr/bin/chromium'] = process.argv.slice(2);
const kSkip = 77;
if (!existsSync(chromiumPath)) {
  console.log(`SKIP: no Chromium at ${chromiumPath} (apt-get install chromium)`);
  process.exit(kSkip);
}
let chromium;
try {
  ({ chromium } = await import('playwright-core'));
} catch {
  console.log('SKIP: playwright-core is not installed (npm ci in viewer/)');
  process.exit(kSkip);
}
mkdirSync(outDir, { recursive: true });

// the browser: no sandbox (root in CI), no GPU (SwiftShader renders WebGL), no network chatter
const browser = await chromium.launch({
  executablePath: chromiumPath,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
         '--disable-background-networking', '--disable-component-update', '--disable-sync',
         '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures += 1;
}

// runs the tool; its stdout
function tool(args) {
  return execFileSync(eldyn, args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
}

// the share of the 3-D view's pixels that are not the background, and their luminance spread,
// with the ground grid hidden (the robot alone)
async function pixelStatistics(page) {
  return page.evaluate(() => {
    window.eldynView.toggles.grid(false);
    window.eldynView.render();
    const src = document.querySelector('#eldyn-canvas canvas');
    const c = document.createElement('canvas');
    c.width = src.width, c.height = src.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(src, 0, 0);
    const px = ctx.getImageData(0, 0, c.width, c.height).data;
    let differ = 0, sum = 0, sum2 = 0;
    const n = px.length / 4;
    for (let i = 0; i < px.length; i += 4) {
      const y = 0.299 * px[i] + 0.587 * px[i + 1] + 0.114 * px[i + 2];
      sum += y, sum2 += y * y;
      if (Math.abs(px[i] - 244) + Math.abs(px[i + 1] - 245) + Math.abs(px[i + 2] - 247) > 30) differ++;
    }
    window.eldynView.toggles.grid(true);
    return { foreground: differ / n, spread: Math.sqrt(Math.max(0, sum2 / n - (sum / n) ** 2)) };
  });
}

// opens a page from file:// and checks what every page must satisfy; the page and the
// milliseconds until the viewer was ready
async function open(html, name) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  const errors = [], requests = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  // every request is seen here; only the page's own file and inline data may be fetched
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (/^(file|data|blob):/.test(url)) return route.continue();
    requests.push(url);
    return route.abort();
  });
  page.on('request', (r) => { if (!/^(file|data|blob):/.test(r.url())) requests.push(r.url()); });
  const t0 = Date.now();
  await page.goto(pathToFileURL(html).href);
  await page.waitForFunction(() => window.eldynView && window.eldynView.ready, null, { timeout: 60000 });
  const ms = Date.now() - t0;
  const readyMs = await page.evaluate(() => window.eldynView.readyMs);
  await page.waitForTimeout(300);
  check(errors.length === 0, `${name}: no console error ${errors.length ? JSON.stringify(errors.slice(0, 3)) : ''}`);
  check(requests.length === 0, `${name}: no network request ${requests.length ? requests.slice(0, 3) : ''}`);
  const stats = await pixelStatistics(page);
  check(stats.foreground > 0.01 && stats.spread > 3,
        `${name}: the 3-D view is not blank (${(100 * stats.foreground).toFixed(1)} % of pixels drawn, luminance spread ${stats.spread.toFixed(1)})`);
  return { page, context, ms, readyMs };
}

// a screenshot of the whole page into OUT_DIR
async function shot(page, file) {
  await page.evaluate(() => window.eldynView.render());
  await page.screenshot({ path: join(outDir, file) });
  console.log(`     screenshot ${join(outDir, file)}`);
}

// the CSV's t and q_<joint> columns, as numbers parsed from the text
function csvColumns(path, joints) {
  const lines = readFileSync(path, 'utf8').trim().split('\n');
  const header = lines[0].split(',');
  const ti = header.indexOf('t'), qi = joints.map((j) => header.indexOf(`q_${j}`));
  const rows = lines.slice(1).map((l) => l.split(',').map(Number));
  return { t: rows.map((r) => r[ti]), q: rows.map((r) => qi.map((i) => r[i])) };
}

// at a few samples' t (and between two samples) the page shows that sample's q, to 1e-9
async function checkRun(page, csv, name) {
  const joints = await page.evaluate(() => window.eldynView.joints);
  const { t, q } = csvColumns(csv, joints);
  const picks = [0, 1, Math.floor(t.length / 3), Math.floor(t.length / 2), t.length - 2, t.length - 1];
  let worst = 0;
  for (const k of picks) {
    const shown = await page.evaluate((tk) => { window.eldynView.setTime(tk); return window.eldynView.q(); }, t[k]);
    shown.forEach((v, i) => { worst = Math.max(worst, Math.abs(v - q[k][i])); });
    // half-way to the next sample: still this sample
    if (k + 1 < t.length) {
      const mid = await page.evaluate((tk) => { window.eldynView.setTime(tk); return window.eldynView.q(); }, (t[k] + t[k + 1]) / 2);
      mid.forEach((v, i) => { worst = Math.max(worst, Math.abs(v - q[k][i])); });
    }
  }
  check(worst <= 1e-9, `${name}: the time slider gives the CSV's q (largest difference ${worst.toExponential(2)})`);
}

const ur5 = join(dataDir, 'example-robot-data/robots/ur_description/urdf/ur5_robot.urdf');

// the UR5 with its Collada meshes: the robot, then with every overlay on
{
  const html = join(outDir, 'view_ur5.html');
  tool(['view', ur5, '--out', html]);
  const { page, context, ms, readyMs } = await open(html, 'UR5 with meshes');
  const visuals = await page.evaluate(() => window.eldynView.visuals);
  check(visuals === 7, `UR5: 7 mesh visuals (${visuals})`);
  await page.evaluate(() => { const v = window.eldynView; v.setStep(1, 380); v.setStep(2, 620); });
  await shot(page, 'view_ur5.png');
  await page.evaluate(() => { const t = window.eldynView.toggles; t.frames(true); t.axes(true); t.com(true); t.boxes(true); });
  await shot(page, 'view_ur5_overlays.png');
  console.log(`     MEASURED UR5 with meshes: ${(statSync(html).size / 1e6).toFixed(2)} MB, loaded in ${ms} ms ` +
              `(${readyMs.toFixed(0)} ms by the page's clock)`);
  await context.close();
}

// an MJCF (primitives through MuJoCo's compiler) and a DH table (links drawn as cylinders)
for (const [name, file, extra] of [['MJCF features.xml', join(dataDir, 'mjcf/features.xml'), []],
                                   ['DH puma560.yaml', join(modelsDir, 'puma560.yaml'), ['--allow-nonphysical']]]) {
  const html = join(outDir, `view_${name.split(' ')[0].toLowerCase()}.html`);
  tool(['view', file, '--quiet', ...extra, '--out', html]);
  const { page, context } = await open(html, name);
  await shot(page, html.replace(/\.html$/, '.png').split('/').pop());
  await context.close();
}

// STL and OBJ meshes, found through --package: the UR5's collision STL on one link, a small OBJ
// (a tetrahedron, written here) on the next
{
  const obj = join(outDir, 'view_tetra.obj');
  writeFileSync(obj, 'v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n');
  const inertial = '<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>';
  const urdf = join(outDir, 'view_stl_obj.urdf');
  writeFileSync(urdf, `<robot name="stl_obj"><link name="base"><visual><geometry>
    <mesh filename="package://erd/robots/ur_description/meshes/ur5/collision/base.stl"/></geometry>
    <material name="blue"><color rgba="0.2 0.4 0.8 1"/></material></visual></link>
    <link name="arm">${inertial}<visual><origin xyz="0 0 0.2"/><geometry><mesh filename="view_tetra.obj" scale="2 2 2"/></geometry></visual></link>
    <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>`);
  const html = join(outDir, 'view_stl_obj.html');
  tool(['view', urdf, '--package', `erd=${join(dataDir, 'example-robot-data')}`, '--out', html]);
  const { page, context } = await open(html, 'STL and OBJ meshes');
  const visuals = await page.evaluate(() => window.eldynView.visuals);
  check(visuals === 2, `STL and OBJ meshes: 2 visuals (${visuals})`);
  await shot(page, 'view_stl_obj.png');
  await context.close();
}

// a run of the UR5 with meshes: the slider against the CSV, the curves
{
  const csv = join(outDir, 'view_ur5_run.csv'), html = join(outDir, 'view_ur5_run.html');
  tool(['simulate', ur5, '--quiet', '--controller', 'computed-torque', '--duration', '3', '--out', csv]);
  tool(['view', ur5, '--run', csv, '--out', html]);
  const { page, context } = await open(html, 'UR5 run');
  await checkRun(page, csv, 'UR5 run');
  await page.evaluate(() => window.eldynView.setTime(1.2));
  await shot(page, 'view_ur5_run.png');
  await context.close();
}

// the Panda, 10 s at 1 kHz (10 001 samples), written by simulate --view
{
  const csv = join(outDir, 'view_panda10.csv'), html = join(outDir, 'view_panda10.html');
  tool(['simulate', join(modelsDir, 'panda.urdf'), '--controller', 'computed-torque', '--duration', '10',
        '--dt', '0.001', '--out', csv, '--view', html]);
  const size = statSync(html).size;
  check(size < 10e6, `Panda 10 s at 1 kHz: the page is under 10 MB (${(size / 1e6).toFixed(2)} MB)`);
  const { page, context, ms, readyMs } = await open(html, 'Panda 10 s run');
  await checkRun(page, csv, 'Panda 10 s run');
  const samples = await page.evaluate(() => window.eldynView.samples);
  console.log(`     MEASURED Panda 10 s run: ${samples} samples, ${(size / 1e6).toFixed(2)} MB, ` +
              `loaded in ${ms} ms (goto to viewer ready; ${readyMs.toFixed(0)} ms from the ` +
              'navigation start by the page\'s clock)');
  await shot(page, 'view_panda10.png');
  await context.close();
}

await browser.close();
console.log(failures ? `${failures} check(s) failed` : 'all checks passed');
process.exit(failures ? 1 : 0);
