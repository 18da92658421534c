// Opens a results folder's REPORT.html in headless Debian Chromium (through playwright-core) and
// checks what a reader would see: the page loads with no console error and no uncaught
// exception, every <img> decoded (the recurrence plots, inline as data URIs), every inline SVG
// figure drawn with a size and with data in it, and every piece of its text laid out by the
// browser's own fonts inside the figure. Keeps a screenshot of its first screen.
//
// usage: node check_report.mjs RESULTS/REPORT.html SCREENSHOT.png
import { chromium } from 'playwright-core';
import { pathToFileURL } from 'node:url';
import { resolve } from 'node:path';

const [report, screenshot] = process.argv.slice(2);
if (!report || !screenshot) {
  console.error('usage: node check_report.mjs REPORT.html SCREENSHOT.png');
  process.exit(2);
}

// the flags this closed network needs (no background connections, no sandbox as root)
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const problems = [];
try {
  const page = await browser.newPage({ viewport: { width: 1200, height: 900 } });
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`uncaught exception: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url().slice(0, 120)}`));
  const response = await page.goto(pathToFileURL(resolve(report)).href, { waitUntil: 'load' });
  if (!response || !response.ok()) problems.push(`REPORT.html did not load: ${response?.status()}`);

  const found = await page.evaluate(() => {
    const out = { images: 0, svgs: 0, texts: 0, problems: [] };
    for (const img of document.images) {
      out.images += 1;
      if (!img.complete || img.naturalWidth === 0) out.problems.push(`image not decoded: ${img.alt}`);
    }
    for (const fig of document.querySelectorAll('figure')) {
      const name = fig.dataset.src;
      const svg = fig.querySelector(':scope > svg');
      if (!svg) continue;
      out.svgs += 1;
      const box = svg.getBoundingClientRect();
      if (box.width < 100 || box.height < 100) {
        out.problems.push(`${name}: drawn ${box.width} x ${box.height} px`);
        continue;
      }
      const marks = svg.querySelectorAll('path, polyline, polygon, circle, rect, line, image').length;
      if (marks < 3) out.problems.push(`${name}: only ${marks} marks drawn`);
      for (const t of svg.querySelectorAll('text')) {
        if (!t.textContent.trim()) continue;
        out.texts += 1;
        const r = t.getBoundingClientRect();
        const tol = 1; // px: the rounding of a glyph's box
        if (r.width === 0 || r.height === 0) out.problems.push(`${name}: text "${t.textContent}" not laid out`);
        else if (r.left < box.left - tol || r.right > box.right + tol
          || r.top < box.top - tol || r.bottom > box.bottom + tol) {
          out.problems.push(`${name}: text "${t.textContent}" outside the figure `
            + `(text ${r.left.toFixed(0)}-${r.right.toFixed(0)} x ${r.top.toFixed(0)}-${r.bottom.toFixed(0)}, `
            + `figure ${box.left.toFixed(0)}-${box.right.toFixed(0)} x ${box.top.toFixed(0)}-${box.bottom.toFixed(0)})`);
        }
      }
    }
    const toc = document.querySelectorAll('nav a').length;
    for (const a of document.querySelectorAll('nav a')) {
      if (!document.getElementById(a.getAttribute('href').slice(1))) out.problems.push(`contents link ${a.textContent} has no target`);
    }
    out.toc = toc;
    return out;
  });
  problems.push(...found.problems);
  if (found.svgs === 0) problems.push('no SVG figure in the page');
  await page.screenshot({ path: screenshot });
  console.log(`REPORT.html in ${await browser.version()}: ${found.svgs} SVG figures (${found.texts} texts), `
    + `${found.images} images, ${found.toc} contents entries; screenshot ${screenshot}`);
} finally {
  await browser.close();
}
if (problems.length) {
  for (const p of problems) console.error(p);
  console.error(`${problems.length} problems`);
  process.exit(1);
}
