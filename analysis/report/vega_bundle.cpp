#include "analysis/report/vega_bundle.hpp"

#include <array>
#include <fstream>
#include <sstream>
#include <utility>

#include "analysis/analysis_error.hpp"

namespace sarbench {

namespace {

// Module name as the others require it, and its file under the javascript
// directory; in dependency order. The browser builds of canvas and loader.
// Geo, projections, voronoi and the rest are not needed by the page's
// charts (and depend on d3 packages Debian does not ship with libjs-vega).
const std::array<std::pair<const char*, const char*>, 20> kModules = {{
    {"vega-util", "vega/vega-util.js"},
    {"vega-canvas", "vega/vega-canvas.browser.js"},
    {"topojson-client", "topojson-client/topojson-client.js"},
    {"vega-time", "vega/vega-time.js"},
    {"vega-format", "vega/vega-format.js"},
    {"vega-loader", "vega/vega-loader.browser.js"},
    {"vega-statistics", "vega/vega-statistics.js"},
    {"vega-dataflow", "vega/vega-dataflow.js"},
    {"vega-scale", "vega/vega-scale.js"},
    {"vega-scenegraph", "vega/vega-scenegraph.js"},
    {"vega-expression", "vega/vega-expression.js"},
    {"vega-event-selector", "vega/vega-event-selector.js"},
    {"vega-selections", "vega/vega-selection.js"},
    {"vega-functions", "vega/vega-functions.js"},
    {"vega-runtime", "vega/vega-runtime.js"},
    {"vega-parser", "vega/vega-parser.js"},
    {"vega-view", "vega/vega-view.js"},
    {"vega-transforms", "vega/vega-transforms.js"},
    {"vega-view-transforms", "vega/vega-view-transforms.js"},
    {"vega-encode", "vega/vega-encode.js"},
}};

// The modules whose exports make up `vega` (as Vega's index re-exports
// them) and those whose exports are dataflow transforms.
constexpr const char* kLoader = R"(
(function () {
  var modules = {};
  window.__sarbenchModule = function (name, body) {
    var module = { exports: {} };
    body(module, module.exports, function (dep) {
      if (!(dep in modules)) throw new Error("vega bundle: " + name + " needs " + dep + ", not inlined");
      return modules[dep];
    });
    modules[name] = module.exports;
  };
  window.__sarbenchVega = function () {
    var vega = {};
    ["vega-statistics", "vega-time", "vega-util", "vega-loader", "vega-scenegraph", "vega-dataflow", "vega-scale",
     "vega-view", "vega-expression", "vega-functions", "vega-parser", "vega-runtime", "vega-event-selector",
     "vega-format"].forEach(function (m) { Object.assign(vega, modules[m]); });
    ["vega-transforms", "vega-view-transforms", "vega-encode"].forEach(function (m) {
      Object.assign(modules["vega-dataflow"].transforms, modules[m]);
    });
    return vega;
  };
})();
)";

}  // namespace

std::string vega_bundle_script(const std::string& javascript_dir) {
  std::string out = kLoader;
  for (const auto& [name, file] : kModules) {
    const std::string path = javascript_dir + "/" + file;
    std::ifstream in(path, std::ios::binary);
    if (!in)
      throw AnalysisInputError(path + ": missing; the HTML page inlines Vega from Debian's libjs-vega "
                                      "(apt-get install libjs-vega)");
    std::ostringstream text;
    text << in.rdbuf();
    std::string body = text.str();
    // Inside <script>: a literal "</script" would end the element early.
    for (std::size_t at = 0; (at = body.find("</script", at)) != std::string::npos; at += 2) body.replace(at, 2, "<\\/");
    out += "__sarbenchModule(\"" + std::string(name) + "\", function (module, exports, require) {\nvar define;\n" + body +
           "\n});\n";
  }
  out += "window.vega = __sarbenchVega();\n";
  return out;
}

}  // namespace sarbench
