#include "report/page_assets.h"

namespace ig::report {

const char* const kPageCss = R"css(
:root { --ink: #1d2329; --muted: #5b6670; --rule: #d9dee3; --band: #f4f6f8; --accent: #1f4e79; }
* { box-sizing: border-box; }
body { margin: 0; font: 14px/1.45 -apple-system, "Segoe UI", "DejaVu Sans", Helvetica, Arial, sans-serif; color: var(--ink); background: #fff; }
header { padding: 22px 36px 14px; border-bottom: 1px solid var(--rule); background: var(--band); }
header h1 { margin: 0 0 4px; font-size: 22px; font-weight: 600; }
header .meta { margin: 0; color: var(--muted); font-size: 12.5px; }
header .meta code { font-size: 12px; }
nav { padding: 8px 36px; border-bottom: 1px solid var(--rule); font-size: 13px; }
nav a { color: var(--accent); margin-right: 18px; text-decoration: none; }
main { padding: 4px 36px 40px; }
section { margin-top: 26px; }
h2 { font-size: 17px; font-weight: 600; margin: 0 0 4px; }
p.note { margin: 0 0 10px; color: var(--muted); max-width: 1100px; }
table.metrics { border-collapse: collapse; font-variant-numeric: tabular-nums; font-size: 13px; }
table.metrics th, table.metrics td { padding: 4px 10px; border-bottom: 1px solid var(--rule); text-align: right; white-space: nowrap; }
table.metrics th { background: var(--band); font-weight: 600; border-bottom: 2px solid #c4ccd4; }
table.metrics td.concept, table.metrics th.concept { text-align: left; white-space: normal; max-width: 340px; }
table.metrics td.method, table.metrics th.method { text-align: left; }
table.metrics tr.first td { border-top: 1px solid #b9c2cb; }
table.metrics tr.overall td { background: #fbfbf4; font-weight: 600; }
table.metrics td.best { color: #0b6e2e; font-weight: 700; }
table.success { margin: 4px 0 18px; }
table.success caption { text-align: left; font-weight: 600; padding: 0 0 6px; white-space: nowrap; }
table.success .n { color: var(--muted); font-size: 12px; }
.swatch { display: inline-block; width: 10px; height: 10px; border-radius: 2px; margin-right: 6px; vertical-align: baseline; }
.chart { margin: 6px 0 4px; }
.montage { border-collapse: collapse; margin: 8px 0 22px; }
.montage caption { text-align: left; font-weight: 600; padding: 4px 0 6px; }
.montage th { font-size: 12px; font-weight: 600; padding: 2px 6px; text-align: center; }
.montage th.concept { text-align: left; font-weight: 500; max-width: 220px; white-space: normal; }
.montage td { padding: 3px 6px; vertical-align: top; text-align: center; }
.montage img { display: block; width: 128px; height: 128px; border: 3px solid #ccc; border-radius: 3px; image-rendering: auto; }
.montage figure { margin: 0; }
.montage figcaption { font-size: 11.5px; color: var(--muted); font-variant-numeric: tabular-nums; }
.montage .exact { color: #0b6e2e; font-weight: 600; }
footer { padding: 14px 36px; color: var(--muted); font-size: 12px; border-top: 1px solid var(--rule); }
)css";

const char* const kErrorCaptureJs = R"js(
window.igErrors = []; window.igWarnings = [];
window.addEventListener('error', function (e) {
  igErrors.push(String(e.message || e.type) + (e.filename ? ' (' + e.filename + ':' + e.lineno + ')' : ''));
}, true);
window.addEventListener('unhandledrejection', function (e) {
  igErrors.push('unhandled rejection: ' + String(e.reason && e.reason.message || e.reason));
});
(function () {
  var text = function (args) { return Array.prototype.map.call(args, String).join(' '); };
  var err = console.error, warn = console.warn;
  console.error = function () { igErrors.push(text(arguments)); return err.apply(console, arguments); };
  console.warn = function () { igWarnings.push(text(arguments)); return warn.apply(console, arguments); };
})();
)js";

const char* const kRenderJs = R"js(
(function () {
  // Data marks a chart drew: scenegraph items of role 'mark' (not axes, legends, titles).
  function dataMarks(node) {
    var n = 0;
    (node.items || []).forEach(function (item) {
      if (item.marktype && item.marktype !== 'group' && item.role === 'mark') n += (item.items || []).length;
      if (item.items) n += dataMarks(item);
    });
    return n;
  }
  function finish(charts) {
    var numbers = Array.prototype.map.call(document.querySelectorAll('[data-check]'), function (el) {
      return {key: el.getAttribute('data-check'), text: el.textContent.trim()};
    });
    var record = {done: true, errors: igErrors, warnings: igWarnings, charts: charts, numbers: numbers};
    document.getElementById('ig-check').textContent = JSON.stringify(record).replace(/</g, '\\u003c');
    document.body.setAttribute('data-ig-done', '1');
  }
  var data;
  try { data = JSON.parse(document.getElementById('ig-data').textContent); }
  catch (e) { igErrors.push('report data: ' + e); finish([]); return; }
  if (typeof vegaEmbed !== 'function') { igErrors.push('vega-embed did not load'); finish([]); return; }
  var jobs = data.charts.map(function (c) {
    return vegaEmbed('#' + c.id, c.spec, {renderer: 'svg', actions: false}).then(function (result) {
      var svg = document.querySelector('#' + c.id + ' svg');
      return {id: c.id, marks: dataMarks(result.view.scenegraph().root),
              width: svg ? Math.round(svg.getBoundingClientRect().width) : 0,
              height: svg ? Math.round(svg.getBoundingClientRect().height) : 0};
    }, function (e) {
      igErrors.push('chart ' + c.id + ': ' + (e && e.message || e));
      return {id: c.id, marks: 0, width: 0, height: 0};
    });
  });
  Promise.all(jobs).then(finish);
})();
)js";

}  // namespace ig::report
