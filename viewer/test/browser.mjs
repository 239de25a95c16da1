// What the browser tests share: headless Chromium (/usr/bin/chromium, or $CHROMIUM) with
// WebGL through the software renderer, and the viewer's page opened and ready.
import { chromium } from 'playwright-core';

/** The browser. CI runs as root (no sandbox there). */
export const launch = () => chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});

/**
 * A new page of `browser` at `url`, once the viewer is ready: { page, errors (the page's
 * exceptions and console errors, collected from here on), meta }. Throws if the page failed.
 */
export async function openViewer(browser, url, viewport) {
  const page = await browser.newPage({ viewport });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(url);
  await page.waitForFunction(() => window.cagerTest && (window.cagerTest.ready || window.cagerTest.error), null, { timeout: 180_000 });
  const err = await page.evaluate(() => window.cagerTest.error);
  if (err) throw new Error(`the page failed to load: ${err}`);
  return { page, errors, meta: await page.evaluate(() => window.cagerTest.meta) };
}
