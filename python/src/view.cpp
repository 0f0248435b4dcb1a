// eldyn._eldyn._view_page: the page of `eldyn view` (viewer/cpp/view.hpp) for a Python model,
// which eldyn.view (python/eldyn/view.py) writes or shows in a notebook.
#include "view.hpp"

#include <pybind11/stl.h>

#include "common.hpp"

namespace eldyn::python {

void bind_view(py::module_& m) {
  m.def(
      "_view_page",
      [](const PyModel& p, const std::optional<std::string>& run,
         const std::map<std::string, std::string>& packages, bool meshes) {
        // the text the model was read from holds its visuals (an expanded .xacro's too)
        view::Options o;
        o.packages = packages, o.meshes = meshes;
        if (p.format == "urdf") o.urdf_text = p.text;
        const std::optional<view::Run> r =
            run ? std::optional(view::read_run(*run, p.model)) : std::nullopt;
        return view::page(p.model, p.model.source(), o, r ? &*r : nullptr);
      },
      py::arg("model"), py::arg("run") = py::none(), py::arg("packages") = py::dict(),
      py::arg("meshes") = true);
  m.def("_view_available", [] { return view::available(); });
  m.def("_view_unavailable_reason", [] { return view::unavailable_reason(); });
}

}  // namespace eldyn::python
