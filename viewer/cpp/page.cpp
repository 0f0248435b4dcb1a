// The page: the model's data as JSON inside <script type="application/json">, then the bundled
// script that draws it. One file, nothing loaded from elsewhere (no CDN, no server).
#include <filesystem>
#include <stdexcept>

#include "page_detail.hpp"

namespace eldyn::view {
namespace {

using detail::Json;

// the grid of a joint slider: steps per coordinate range
constexpr int kSliderSteps = 1001;

// the visuals the model's file gives, or its links drawn when it gives none
Geometry geometry(const Model& model, const std::string& path, const Options& options) {
  const ModelFormat format = model_format(path);
  Geometry g;
  if (format == ModelFormat::urdf) g = urdf_geometry(model, path, options);
  if (format == ModelFormat::mjcf) g = mjcf_geometry(model, path, options);
  return g.visuals.empty() ? link_geometry(model) : g;
}

// one visual's record
Json visual_json(const Visual& v) {
  Json j;
  j["body"] = v.body, j["type"] = v.type, j["pose"] = detail::pose_json(v.pose);
  if (!v.size.empty()) j["size"] = v.size;
  if (v.mesh >= 0) j["mesh"] = v.mesh, j["scale"] = {v.scale.x(), v.scale.y(), v.scale.z()};
  if (v.color) j["color"] = {(*v.color)[0], (*v.color)[1], (*v.color)[2], (*v.color)[3]};
  return j;
}

// one mesh's record
Json mesh_json(const Mesh& m) {
  Json j;
  j["name"] = m.name, j["format"] = m.format;
  if (m.format == "raw")
    j["vertices"] = m.vertices, j["faces"] = m.faces;
  else
    j["data"] = m.data;
  return j;
}

// everything the page shows
Json page_json(const Model& model, const std::string& path, const Options& options,
               const Run* run) {
  const Geometry g = geometry(model, path, options);
  Json j;
  j["format"] = 1, j["name"] = model.name(),
  j["source"] = std::filesystem::path(path).filename().string();
  j["convention"] = model.convention(), j["root"] = model.root_name();
  j["joints"] = model.joint_names(), j["length_scale"] = length_scale(model);
  j["bodies"] = detail::bodies_json(model);
  j["visuals"] = Json::array(), j["meshes"] = Json::array();
  for (const Visual& v : g.visuals) j["visuals"].push_back(visual_json(v));
  for (const Mesh& m : g.meshes) j["meshes"].push_back(mesh_json(m));
  if (run)
    j["run"] = detail::run_json(model, *run);
  else
    j["sliders"] = detail::sliders_json(model, kSliderSteps);
  return j;
}

// JSON safe inside <script>: no "</" that could close the element
std::string script_safe(std::string s) {
  for (size_t i = s.find("</"); i != std::string::npos; i = s.find("</", i + 3))
    s.replace(i, 2, "<\\/");
  return s;
}

// a name safe as HTML text
std::string html_text(const std::string& s) {
  std::string out;
  for (char c : s)
    out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

}  // namespace

std::string page(const Model& model, const std::string& model_path, const Options& options,
                 const Run* run) {
  if (!available()) throw std::invalid_argument(unavailable_reason());
  const std::string data = script_safe(page_json(model, model_path, options, run)
                                           .dump(-1, ' ', false, Json::error_handler_t::replace));
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"generator\" content=\"eldyn view\">\n<title>" +
         html_text(model.name()) +
         " - eldyn view</title>\n</head>\n<body>\n"
         "<script type=\"application/json\" id=\"eldyn-data\">" +
         data + "</script>\n<script>" + bundle() + "</script>\n</body>\n</html>\n";
}

}  // namespace eldyn::view
