// The tutor's end-to-end run in headless Chromium, driven by playwright-core
// (xtask/src/tutor_tests.rs installs it and checks what this writes).
//
// node e2e.cjs URL CHROMIUM OUT_DIR, with PLAYWRIGHT_CORE the package's directory,
// TUTOR_STATES the states to check and TUTOR_CATALOGUE a JSON file of scene texts.
// Writes OUT_DIR/results.json and, per checked state K, state-K.toml, frame-K.rgba (the
// bytes illume drew in the page) and canvas-K.rgba (the canvas's pixels), tutor.c, and
// scene-NAME.rgba for each catalogue scene.
'use strict';

const fs = require('fs');
const path = require('path');
const { chromium } = require(process.env.PLAYWRIGHT_CORE);

const [url, executable, out] = process.argv.slice(2);

async function main() {
  const browser = await chromium.launch({
    executablePath: executable,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking'],
  });
  const results = { console: [], requests: [], checks: {}, bench: {}, states: [] };
  try {
    const page = await browser.newPage({ viewport: { width: 1500, height: 1000 } });
    page.on('console', (m) => {
      if (m.type() === 'error' || m.type() === 'warning') results.console.push(`${m.type()}: ${m.text()}`);
    });
    page.on('pageerror', (e) => results.console.push(`pageerror: ${e.message}`));
    page.on('request', (r) => results.requests.push(r.url()));
    await page.goto(url);
    await page.waitForFunction(() => window.tutor && window.tutor.ready, null, { timeout: 60000 });
    const frames = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const frame = () => page.evaluate(() => window.tutor.frame());
    await frames();
    const first = await frame();

    // Drag the shininess up by 60 pixels.
    const number = page.locator('span.num[data-p="mat.shininess"]');
    const box = await number.boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await number.hover();
    results.help = await page.locator('#help').textContent();
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2 - 6 * i);
    await page.mouse.up();
    await frames();
    const dragged = await frame();
    results.checks.shininess_after_drag = await page.locator('span.num[data-p="mat.shininess"]').textContent();
    results.checks.drag_changes_picture = dragged !== first;

    // Phong.
    await page.locator('input[name=shading][value=phong]').check();
    await frames();
    const phong = await frame();
    results.checks.phong_changes_picture = phong !== dragged;

    // Orbit by dragging the picture, zoom by the wheel.
    const view = await page.locator('#view').boundingBox();
    await page.mouse.move(view.x + 200, view.y + 200);
    await page.mouse.down();
    await page.mouse.move(view.x + 260, view.y + 220, { steps: 4 });
    await page.mouse.up();
    await page.mouse.wheel(0, -200);
    await frames();
    const orbited = await frame();
    results.checks.orbit_changes_picture = orbited !== phong;

    // The vectors under the mouse.
    await page.mouse.move(view.x + view.width / 2, view.y + view.height / 2);
    results.checks.probe = await page.locator('#dots').textContent();

    const record = async (name) => {
      await frames();
      const [toml, f, c] = await page.evaluate(() => [window.tutor.exportToml(), window.tutor.frame(), window.tutor.canvas()]);
      fs.writeFileSync(path.join(out, `state-${name}.toml`), toml);
      fs.writeFileSync(path.join(out, `frame-${name}.rgba`), Buffer.from(f, 'base64'));
      fs.writeFileSync(path.join(out, `canvas-${name}.rgba`), Buffer.from(c, 'base64'));
      results.states.push(name);
    };
    await record('ui');

    // Reset, then drop the exported scene file on the page: the same picture again.
    const uiFrame = await frame();
    const uiToml = fs.readFileSync(path.join(out, 'state-ui.toml'), 'utf8');
    await page.locator('#reset').click();
    await frames();
    results.checks.reset_changes_picture = (await frame()) !== uiFrame;
    await page.evaluate((text) => {
      const data = new DataTransfer();
      data.items.add(new File([text], 'tutor.toml', { type: 'application/toml' }));
      document.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
    }, uiToml);
    await page.waitForFunction((t) => window.tutor.exportToml() === t, uiToml, { timeout: 10000 });
    await frames();
    results.checks.dropped_file_restores_picture = (await frame()) === uiFrame;
    fs.writeFileSync(path.join(out, 'tutor.c'), await page.evaluate(() => window.tutor.exportC()));

    // More states for the exactness of the wasm build, each a list of commands.
    const states = JSON.parse(process.env.TUTOR_STATES);
    for (const [name, commands] of Object.entries(states)) {
      await page.evaluate((cs) => { window.tutor.call({ cmd: 'reset' }); for (const c of cs) window.tutor.call(c); }, commands);
      await record(name);
    }

    // Every catalogue scene the page can load (no OBJ files), drawn by the wasm build.
    const catalogue = JSON.parse(fs.readFileSync(process.env.TUTOR_CATALOGUE, 'utf8'));
    results.catalogue = [];
    // Each once through illume_render and once through its GL calls on illume_gl's
    // Context (whose rayon pool cannot start in wasm).
    for (const { name, text } of catalogue) {
      const entry = { name };
      for (const [suffix, gl] of [['', false], ['-gl', true]]) {
        const r = await page.evaluate(([t, g]) => window.tutor.renderScene(t, g), [text, gl]);
        if (r.error) entry.error = r.error;
        else fs.writeFileSync(path.join(out, `scene-${name}${suffix}.rgba`), Buffer.from(r.frame, 'base64'));
      }
      results.catalogue.push(entry);
    }

    // Frame times, single-threaded: the Gouraud teapot with one light, and Phong with a
    // spotlight, 512 x 512.
    const bench = async (name, commands) => {
      const [render, draw] = await page.evaluate((cs) => {
        window.tutor.call({ cmd: 'reset' });
        for (const c of cs) window.tutor.call(c);
        window.tutor.bench(3);
        return [window.tutor.bench(21), window.tutor.benchDraw(21)];
      }, commands);
      const stats = (ms) => {
        ms.sort((a, b) => a - b);
        return { median_ms: ms[10], min_ms: ms[0], max_ms: ms[20] };
      };
      results.bench[name] = { render: stats(render), render_and_show: stats(draw) };
    };
    await bench('gouraud teapot, one light', []);
    await bench('phong teapot, spotlight', [
      { cmd: 'option', name: 'shading', value: 'phong' },
      { cmd: 'set', param: 'l0.spot_cutoff', value: 25 },
      { cmd: 'set', param: 'l0.spot_exponent', value: 10 },
    ]);
    // The README's screenshot: a gold teapot over a floor with its shadow, under a
    // spotlight, the Lights page, and the vectors at a point of the spout's side.
    await page.evaluate(() => {
      const t = window.tutor;
      t.call({ cmd: 'reset' });
      for (const [name, value] of [['floor', 'on'], ['shadow', 'on'], ['preset', 'gold'], ['page', 'spot']]) {
        t.call({ cmd: 'option', name, value });
      }
      t.call({ cmd: 'set', param: 'l0.spot_cutoff', value: 35 });
      t.call({ cmd: 'set', param: 'l0.spot_exponent', value: 4 });
      t.call({ cmd: 'orbit', azimuth: 25, elevation: 12 });
    });
    await frames();
    await page.mouse.move(view.x + view.width * 0.42, view.y + view.height * 0.45);
    await frames();
    await page.screenshot({ path: path.join(out, 'page.png'), clip: { x: 0, y: 0, width: 1500, height: 850 } });
  } finally {
    await browser.close();
  }
  fs.writeFileSync(path.join(out, 'results.json'), JSON.stringify(results, null, 2));
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
