// Opens a page written by `cuik view` in headless Chromium and checks what a person would see:
// both canvases render something (not one colour), the console stays free of errors, moving the
// animation slider moves the mechanism (its canvas changes) and moving it back restores the
// picture. Software GL (SwiftShader): the machines have no GPU.
//   node viewer_check.cjs PAGE.html [SCREENSHOT.png]
const path = require('path');
const { chromium } = require(path.join(__dirname, '../../client/viewer/node_modules/playwright-core'));

const CHROMIUM = process.env.CUIK_CHROMIUM || '/usr/bin/chromium';
const ARGS = ['--no-sandbox', '--headless=new', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
              '--disable-dev-shm-usage'];

let failures = 0;
function Check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) ++failures;
}

// Pixel statistics of PNG screenshots, decoded by the browser: the number of distinct colours of
// the first, and how many pixels differ between the first and each other one.
async function Compare(page, pngs) {
  return page.evaluate(async (list) => {
    const decode = async (b64) => {
      const img = new Image();
      img.src = 'data:image/png;base64,' + b64;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      return g.getImageData(0, 0, c.width, c.height).data;
    };
    const images = await Promise.all(list.map(decode));
    const colours = new Set();
    const first = images[0];
    for (let i = 0; i < first.length; i += 4) colours.add((first[i] << 16) | (first[i + 1] << 8) | first[i + 2]);
    const differing = images.slice(1).map((img) => {
      if (img.length !== first.length) return -1;
      let n = 0;
      for (let i = 0; i < img.length; i += 4)
        if (img[i] !== first[i] || img[i + 1] !== first[i + 1] || img[i + 2] !== first[i + 2]) ++n;
      return n;
    });
    return { colours: colours.size, pixels: first.length / 4, differing };
  }, pngs.map((b) => b.toString('base64')));
}

async function Main() {
  const [page_file, screenshot] = process.argv.slice(2);
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: ARGS, timeout: 30000 });
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    const page = await context.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    const started = Date.now();
    await page.goto('file://' + path.resolve(page_file));
    await page.waitForFunction(() => window.cuikViewer && window.cuikViewer.ready, null, { timeout: 30000 });
    console.log(`page ready in ${Date.now() - started} ms`);
    const frames = await page.evaluate(() => window.cuikViewer.frames);
    Check(frames > 2, `the page animates ${frames} frames`);

    const mech = page.locator('#mechanism');
    const cspace = page.locator('#cspace');
    const slider = page.locator('#frame');
    const m0 = await mech.screenshot();
    const c0 = await cspace.screenshot();
    await slider.fill(String(Math.floor(frames / 3)));
    const label = await page.locator('#frame-label').textContent();
    Check(label.startsWith(`frame ${Math.floor(frames / 3) + 1} `), `the slider set the frame (${label})`);
    const m1 = await mech.screenshot();
    const c1 = await cspace.screenshot();
    await slider.fill('0');
    const m2 = await mech.screenshot();
    const c2 = await cspace.screenshot();

    const blank = await Compare(page, [m0, m1, m2]);
    const space = await Compare(page, [c0, c1, c2]);
    Check(blank.colours > 16, `mechanism canvas not blank (${blank.colours} colours)`);
    Check(space.colours > 16, `configuration-space canvas not blank (${space.colours} colours)`);
    const moved = blank.differing[0], back = blank.differing[1];
    Check(moved > blank.pixels * 0.002, `slider moved the mechanism (${moved} of ${blank.pixels} pixels changed)`);
    Check(back === 0, `slider back to frame 1 restores the mechanism (${back} pixels differ)`);
    Check(space.differing[0] > 0 && space.differing[1] === 0,
          `the frame marker follows in the configuration space (${space.differing.join(', ')} pixels differ)`);

    // The projection is chosen in the page: another variable changes the configuration-space view.
    const options = await page.locator('#var-z option').evaluateAll((os) => os.map((o) => o.value));
    const current = await page.locator('#var-z').inputValue();
    const other = options.find((v) => v && v !== current);
    await page.locator('#var-z').selectOption(other);
    const c3 = await cspace.screenshot();
    const projected = await Compare(page, [c0, c3]);
    Check(projected.differing[0] > 0, `choosing Z = ${other} redraws the projection`);
    await page.locator('#var-z').selectOption(current);

    // Play advances the frames by itself; Pause stops them.
    await page.locator('#play').click();
    await page.waitForFunction(() => window.cuikViewer.frame() > 2, null, { timeout: 10000 });
    await page.locator('#play').click();
    const paused = await page.evaluate(() => window.cuikViewer.frame());
    await page.waitForTimeout(300);
    Check(paused > 2 && (await page.evaluate(() => window.cuikViewer.frame())) === paused,
          `Play ran to frame ${paused + 1} and Pause held it`);
    await slider.fill('0');

    // The translucency slider changes the boxes' look.
    const before = await cspace.screenshot();
    await page.locator('#opacity').fill('1');
    const opaque = await Compare(page, [before, await cspace.screenshot()]);
    Check(opaque.differing[0] > 0, `the translucency slider redraws the boxes (${opaque.differing[0]} pixels)`);
    await page.locator('#opacity').fill('0.5');

    // Toggling the mechanism layer off empties its view; on again restores it.
    await page.locator('#layer-mechanism').setChecked(false);
    const off = await Compare(page, [await mech.screenshot()]);
    Check(off.colours < blank.colours, `hiding the mechanism layer clears it (${off.colours} colours)`);
    await page.locator('#layer-mechanism').setChecked(true);

    if (screenshot) {
      await slider.fill(String(Math.floor(frames / 5)));
      await page.screenshot({ path: screenshot });
      console.log(`screenshot: ${screenshot}`);
    }
    Check(errors.length === 0, `no console errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
  } finally {
    await browser.close();
  }
  console.log(failures ? `${failures} checks failed` : 'all checks passed');
  process.exit(failures ? 1 : 0);
}

const deadline = setTimeout(() => { console.log('FAIL: timed out after 60 s'); process.exit(1); }, 60000);
deadline.unref();
Main().catch((e) => { console.log('FAIL: ' + (e && e.stack ? e.stack : e)); process.exit(1); });
