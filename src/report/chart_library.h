#pragma once
// The charting library the report inlines: Vega, Vega-Lite and vega-embed,
// installed from the npm registry at the versions package-lock.json pins
// (scripts/setup.sh runs `npm ci`), read at run time from
// <data dir>/node_modules/ (core/paths.h).
#include <string>

namespace ig::report {

struct ChartLibrary {
  struct Script {
    std::string name, version, source;  // npm package, its version, the .min.js text
  };
  Script vega, vega_lite, vega_embed;
};

// Throws ig::Error naming the missing file and the setup step that installs it.
ChartLibrary load_chart_library();

}  // namespace ig::report
