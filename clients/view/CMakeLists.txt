# The page of `mpcg view` (docs/view.md), laid out in the build tree as
# clients/view/web: our files and uPlot, installed from the npm registry by
# `npm ci` from the committed package-lock.json at build time, so the page
# needs no network when it is served. The same `npm ci` brings
# playwright-core, which the browser test uses to drive Debian's chromium.
find_program(MPCG_NPM npm REQUIRED)
set(npm_dir ${CMAKE_CURRENT_BINARY_DIR}/npm)
set(web_dir ${CMAKE_CURRENT_BINARY_DIR}/web)
set(MPCG_VIEW_WEB_DIR ${web_dir} PARENT_SCOPE)
set(MPCG_VIEW_NODE_MODULES ${npm_dir}/node_modules CACHE INTERNAL "the view's npm modules")
set(uplot ${npm_dir}/node_modules/uplot/dist)

add_custom_command(
  OUTPUT ${uplot}/uPlot.iife.min.js ${uplot}/uPlot.min.css
  COMMAND ${CMAKE_COMMAND} -E make_directory ${npm_dir}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${npm_dir}
  # No install scripts: nothing may download a browser or a binary.
  COMMAND ${MPCG_NPM} ci --prefix ${npm_dir} --ignore-scripts --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "npm ci: uPlot and playwright-core for mpcg view")

file(GLOB page_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
add_custom_command(
  OUTPUT ${web_dir}/index.html
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/web ${web_dir}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${web_dir}/vendor
  COMMAND ${CMAKE_COMMAND} -E copy ${uplot}/uPlot.iife.min.js ${uplot}/uPlot.min.css
          ${web_dir}/vendor/
  DEPENDS ${page_files} ${uplot}/uPlot.iife.min.js ${uplot}/uPlot.min.css
  COMMENT "the page of mpcg view")
add_custom_target(mpcg_view_web DEPENDS ${web_dir}/index.html)
