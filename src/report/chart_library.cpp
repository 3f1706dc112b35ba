#include "report/chart_library.h"

#include <filesystem>

#include "core/files/atomic_file.h"
#include "core/error.h"
#include "core/files/json_file.h"
#include "core/paths.h"

namespace ig::report {

namespace {

ChartLibrary::Script load(const std::string& package, const std::string& min_js) {
  const std::string dir = data_path("node_modules/" + package);
  const std::string js = dir + "/build/" + min_js, pkg = dir + "/package.json";
  if (!std::filesystem::exists(js) || !std::filesystem::exists(pkg))
    fail(js, "file", "missing: the report's charting library is not installed (run `bash scripts/setup.sh`, which runs `npm ci` in " +
                         data_dir() + ")");
  ChartLibrary::Script s;
  s.name = package;
  s.version = read_json(pkg).value("version", "");
  s.source = read_text(js);
  return s;
}

}  // namespace

ChartLibrary load_chart_library() {
  return {load("vega", "vega.min.js"), load("vega-lite", "vega-lite.min.js"), load("vega-embed", "vega-embed.min.js")};
}

}  // namespace ig::report
