#include "client/view_page.h"

#include <stdexcept>
#include <utility>
#include <vector>

#include "client/view_assets.h"

namespace cuik {
namespace {

constexpr char kDataOpen[] = "<script type=\"application/json\" id=\"cuik-data\">";

// "</" may not appear inside a <script> element; "<\/" is the same JSON string.
std::string ScriptSafeJson(const nlohmann::json& data) {
  const std::string text = data.dump();
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

std::string HtmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string ViewerPage(const nlohmann::json& data, const std::string& title) {
  const std::vector<std::pair<std::string, std::string>> fills = {
      {"@CUIK_TITLE@", HtmlEscape(title)},
      {"@CUIK_DATA@", ScriptSafeJson(data)},
      {"@THREE_CORE@", ViewerAsset("three_core")},
      {"@THREE_MODULE@", ViewerAsset("three_module")},
      {"@THREE_ORBIT@", ViewerAsset("three_orbit")},
      {"@CUIK_VIEWER@", ViewerAsset("viewer")},
  };
  // Each marker occurs once in the template; fills are not searched again (they are large and
  // could contain anything).
  const std::string& page = ViewerAsset("page");
  std::string out;
  size_t at = 0;
  while (true) {
    size_t best = std::string::npos;
    const std::pair<std::string, std::string>* fill = nullptr;
    for (const auto& f : fills) {
      const size_t p = page.find(f.first, at);
      if (p < best) best = p, fill = &f;
    }
    if (!fill) break;
    out.append(page, at, best - at);
    out += fill->second;
    at = best + fill->first.size();
  }
  out.append(page, at);
  return out;
}

nlohmann::json EmbeddedViewData(const std::string& page) {
  const size_t open = page.find(kDataOpen);
  if (open == std::string::npos) throw std::invalid_argument("no cuik-data script in the page");
  const size_t begin = open + sizeof kDataOpen - 1;
  const size_t end = page.find("</script>", begin);
  if (end == std::string::npos) throw std::invalid_argument("unterminated cuik-data script");
  return nlohmann::json::parse(page.substr(begin, end - begin));
}

}  // namespace cuik
