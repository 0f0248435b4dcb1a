# The viewer (`eldyn view`, docs/view.md): the page's script (src/*.js: three.js and its loaders,
# uPlot, from npm) bundled by esbuild into one asset, embedded into the tool as a generated C++
# source; and eldyn_view, the C++ that writes the page (cpp/). Without Node.js or the npm modules
# (viewer/node_modules, `npm ci` here; scripts/install-deps runs it) everything else builds and
# `eldyn view` says why the viewer was left out.
option(ELDYN_BUILD_VIEWER "Bundle the browser viewer of eldyn view (needs Node.js and viewer/'s npm modules)" ON)
set(ELDYN_VIEWER_MISSING "")
find_program(ELDYN_NODE NAMES node nodejs)
if(NOT ELDYN_BUILD_VIEWER)
  set(ELDYN_VIEWER_MISSING "it was configured with -DELDYN_BUILD_VIEWER=OFF")
elseif(NOT ELDYN_NODE)
  set(ELDYN_VIEWER_MISSING "Node.js was not found when it was configured, scripts/install-deps installs it, then scripts/build configures again")
elseif(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/esbuild OR
       NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/three OR
       NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/uplot)
  set(ELDYN_VIEWER_MISSING "viewer/node_modules is missing, npm ci in viewer/ (scripts/install-deps runs it), then configure again (scripts/build)")
endif()

set(ELDYN_VIEWER_BUNDLE "" PARENT_SCOPE)
file(GLOB view_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/*.cpp)
list(REMOVE_ITEM view_sources ${CMAKE_CURRENT_SOURCE_DIR}/cpp/bundle_missing.cpp)
if(ELDYN_VIEWER_MISSING STREQUAL "")
  # src/*.js -> viewer.js (bundle.mjs: esbuild, minified, the CSS as text) -> viewer_bundle.cpp
  file(GLOB js_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js
       ${CMAKE_CURRENT_SOURCE_DIR}/src/*.css)
  set(bundle_js ${CMAKE_CURRENT_BINARY_DIR}/viewer.js)
  set(bundle_cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.cpp)
  add_custom_command(OUTPUT ${bundle_js}
    COMMAND ${ELDYN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/bundle.mjs ${bundle_js}
    DEPENDS ${js_sources} ${CMAKE_CURRENT_SOURCE_DIR}/bundle.mjs
            ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
    COMMENT "Bundling the viewer's script (esbuild)")
  add_custom_command(OUTPUT ${bundle_cpp}
    COMMAND ${ELDYN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/embed.mjs ${bundle_js} ${bundle_cpp}
    DEPENDS ${bundle_js} ${CMAKE_CURRENT_SOURCE_DIR}/embed.mjs
    COMMENT "Embedding the viewer's script")
  list(APPEND view_sources ${bundle_cpp})
  set(ELDYN_VIEWER_BUNDLE ${bundle_js} PARENT_SCOPE)
  message(STATUS "eldyn: viewer bundled with esbuild (Node.js ${ELDYN_NODE})")
else()
  list(APPEND view_sources ${CMAKE_CURRENT_SOURCE_DIR}/cpp/bundle_missing.cpp)
  message(STATUS "eldyn: the viewer (eldyn view) is left out: ${ELDYN_VIEWER_MISSING}")
endif()
set(ELDYN_VIEWER_MISSING "${ELDYN_VIEWER_MISSING}" PARENT_SCOPE)

add_library(eldyn_view STATIC ${view_sources})
target_include_directories(eldyn_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpp)
target_link_libraries(eldyn_view PUBLIC eldyn nlohmann_json::nlohmann_json
                      PRIVATE urdfdom::urdfdom_model)
target_compile_options(eldyn_view PRIVATE -Wall -Wextra)
target_compile_definitions(eldyn_view PRIVATE "ELDYN_VIEWER_MISSING=\"${ELDYN_VIEWER_MISSING}\"")
if(ELDYN_HAVE_MUJOCO)
  target_include_directories(eldyn_view SYSTEM PRIVATE ${ELDYN_MUJOCO_INCLUDE_DIR})
  target_link_libraries(eldyn_view PRIVATE ${ELDYN_MUJOCO_LIBRARY})
  target_compile_definitions(eldyn_view PRIVATE ELDYN_HAVE_MUJOCO=1)
endif()
