# The browser viewer. The served folder is assembled in the build tree: the sources of web/
# (index.html, css/, js/) and, under vendor/, the npm libraries they import, installed from
# package-lock.json with `npm ci` and copied in. riserd serves it with `--web build/<preset>/viewer`;
# nothing is fetched at run time. playwright-core (a dev dependency) is for the browser test.
find_program(RISER_NPM npm)
if(NOT RISER_NPM)
  message(FATAL_ERROR "npm not found: the browser viewer's libraries are installed with npm. "
                      "Run scripts/deps (it installs nodejs and npm), or configure with "
                      "-DRISER_BUILD_WEB=OFF to build without the viewer.")
endif()

set(RISER_WEB_ROOT ${CMAKE_BINARY_DIR}/viewer CACHE INTERNAL "the assembled browser viewer")
set(RISER_WEB_NODE_MODULES ${CMAKE_CURRENT_BINARY_DIR}/npm/node_modules
    CACHE INTERNAL "npm packages of the browser viewer")

set(npm_dir ${CMAKE_CURRENT_BINARY_DIR}/npm)
set(npm_stamp ${npm_dir}/node_modules/.riser-installed)
add_custom_command(
  OUTPUT ${npm_stamp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${npm_dir}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${npm_dir}
  COMMAND ${RISER_NPM} ci --prefix ${npm_dir} --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${npm_stamp}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "Installing the viewer's npm packages (npm ci)"
  VERBATIM)

file(GLOB_RECURSE web_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/index.html ${CMAKE_CURRENT_SOURCE_DIR}/css/*
     ${CMAKE_CURRENT_SOURCE_DIR}/js/*)
set(web_stamp ${CMAKE_CURRENT_BINARY_DIR}/web-assembled.stamp)
add_custom_command(
  OUTPUT ${web_stamp}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${RISER_WEB_ROOT}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${RISER_WEB_ROOT}/vendor/uplot
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/index.html ${RISER_WEB_ROOT}
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/css ${RISER_WEB_ROOT}/css
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/js ${RISER_WEB_ROOT}/js
  COMMAND ${CMAKE_COMMAND} -E copy ${npm_dir}/node_modules/uplot/dist/uPlot.esm.js
          ${npm_dir}/node_modules/uplot/dist/uPlot.min.css
          ${npm_dir}/node_modules/uplot/LICENSE ${RISER_WEB_ROOT}/vendor/uplot
  COMMAND ${CMAKE_COMMAND} -E touch ${web_stamp}
  DEPENDS ${web_sources} ${npm_stamp}
  COMMENT "Assembling the browser viewer in ${RISER_WEB_ROOT}"
  VERBATIM)
add_custom_target(riser_web ALL DEPENDS ${web_stamp})
