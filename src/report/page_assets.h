#pragma once
// The page's own style sheet and scripts (inlined into every report).
namespace ig::report {

extern const char* const kPageCss;
// Runs first: records every error and warning the page raises (uncaught
// exceptions, rejected promises, console.error/warn) into window.igErrors /
// window.igWarnings, so the browser test can read them from the DOM.
extern const char* const kErrorCaptureJs;
// Runs last: embeds every chart of #ig-data with vega-embed, then writes the
// check record into #ig-check (a JSON script element): which charts drew
// how many data marks, the text of every [data-check] element, the errors
// and warnings, and done = true; sets body[data-ig-done].
extern const char* const kRenderJs;

}  // namespace ig::report
