# The 3D viewer of HTML reports: viewer/src/*.js and three.js (npm, versions pinned in
# package-lock.json) bundled by esbuild into one script, compiled into libtaut as
# taut::report::kViewerScript. Built in the build tree; the source tree gets no node_modules.
# Included from src/CMakeLists.txt, so that the generated source belongs to the library's directory.
set(VIEWER_SRC ${PROJECT_SOURCE_DIR}/viewer)
set(VIEWER_DIR ${PROJECT_BINARY_DIR}/viewer)
set(VIEWER_BUNDLE ${VIEWER_DIR}/viewer.bundle.js)
set(VIEWER_SOURCES ${VIEWER_SRC}/src/viewer.js ${VIEWER_SRC}/src/atlas.js)
set(VIEWER_CPP ${PROJECT_BINARY_DIR}/src/viewer_script.cpp)

if(TAUT_VIEWER)
  find_program(NPM_EXECUTABLE npm)
  find_program(NODE_EXECUTABLE node)
  if(NOT NPM_EXECUTABLE OR NOT NODE_EXECUTABLE)
    message(FATAL_ERROR "The report viewer needs Node.js and npm (scripts/install-deps.sh installs them), "
                        "or configure with -DTAUT_VIEWER=OFF for reports without the 3D view")
  endif()
  set(TAUT_NODE_EXECUTABLE ${NODE_EXECUTABLE} CACHE INTERNAL "node, for the browser test")
  configure_file(${VIEWER_SRC}/package.json ${VIEWER_DIR}/package.json COPYONLY)
  configure_file(${VIEWER_SRC}/package-lock.json ${VIEWER_DIR}/package-lock.json COPYONLY)
  add_custom_command(
    OUTPUT ${VIEWER_DIR}/node_modules/.package-lock.json
    COMMAND ${NPM_EXECUTABLE} ci --no-audit --no-fund --loglevel=error
    DEPENDS ${VIEWER_DIR}/package-lock.json
    WORKING_DIRECTORY ${VIEWER_DIR}
    COMMENT "npm ci (three.js, esbuild; playwright-core and pngjs for the browser test)")
  add_custom_command(
    OUTPUT ${VIEWER_BUNDLE}
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${VIEWER_SRC}/src ${VIEWER_DIR}/src
    COMMAND ${NPM_EXECUTABLE} run --silent build
    DEPENDS ${VIEWER_SOURCES} ${VIEWER_DIR}/node_modules/.package-lock.json
    WORKING_DIRECTORY ${VIEWER_DIR}
    COMMENT "Bundling the report viewer (esbuild)")
else()
  file(WRITE ${VIEWER_BUNDLE}
       "document.getElementById('taut-view').textContent = 'This taut was built without the 3D viewer (TAUT_VIEWER=OFF).';\n")
endif()

add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/src/viewer_script.cpp
  COMMAND ${CMAKE_COMMAND} -DINPUT=${VIEWER_BUNDLE} -DOUTPUT=${PROJECT_BINARY_DIR}/src/viewer_script.cpp
          -DNAMESPACE=taut::report -DSYMBOL=kViewerScript -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${VIEWER_BUNDLE} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding the report viewer")
