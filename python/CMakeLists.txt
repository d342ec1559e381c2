# The Python module `fascia`: the compiled part `fascia._fascia` (fascia_module.cpp) and the
# package around it (fascia/__init__.py), laid out in the build tree as an importable package:
# PYTHONPATH=<build>/python python3 -c "import fascia".
set(FASCIA_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/fascia)
pybind11_add_module(fascia_python MODULE fascia_module.cpp)
set_target_properties(fascia_python PROPERTIES OUTPUT_NAME _fascia LIBRARY_OUTPUT_DIRECTORY ${FASCIA_PYTHON_PACKAGE_DIR})
target_link_libraries(fascia_python PRIVATE fascia::fascia fascia_warnings)
configure_file(fascia/__init__.py ${FASCIA_PYTHON_PACKAGE_DIR}/__init__.py COPYONLY)

if(FASCIA_BUILD_TESTS)
  # The pytest suite (python/tests), run by ctest with the module of this tree and its CLI.
  add_test(NAME python_module COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_module PROPERTIES TIMEOUT 1800
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;FASCIA_CLI=$<TARGET_FILE:fascia_cli>;FASCIA_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# ---- The viewer (`fascia view`, python/fascia/viewer.py) and its page ------------------------
configure_file(fascia/viewer.py ${FASCIA_PYTHON_PACKAGE_DIR}/viewer.py COPYONLY)
# The page is bundled with three.js from npm (python/viewer_page/package-lock.json pins every
# package) into the package's viewer_page/, the only folder the viewer serves. Without npm the
# module is built without it and `fascia view` says how to get it.
find_program(FASCIA_NPM npm)
if(FASCIA_NPM)
  set(VIEWER_NPM_DIR ${CMAKE_CURRENT_BINARY_DIR}/viewer_npm)
  set(VIEWER_PAGE_SRC ${CMAKE_CURRENT_SOURCE_DIR}/viewer_page)
  set(VIEWER_PAGE_OUT ${FASCIA_PYTHON_PACKAGE_DIR}/viewer_page)
  add_custom_command(OUTPUT ${VIEWER_NPM_DIR}/node_modules/.package-lock.json
    COMMAND ${CMAKE_COMMAND} -E make_directory ${VIEWER_NPM_DIR}
    COMMAND ${CMAKE_COMMAND} -E copy ${VIEWER_PAGE_SRC}/package.json ${VIEWER_PAGE_SRC}/package-lock.json ${VIEWER_NPM_DIR}
    COMMAND ${FASCIA_NPM} ci --no-audit --no-fund --loglevel=error
    WORKING_DIRECTORY ${VIEWER_NPM_DIR}
    DEPENDS ${VIEWER_PAGE_SRC}/package.json ${VIEWER_PAGE_SRC}/package-lock.json
    COMMENT "npm ci: three.js, esbuild and puppeteer-core for the viewer's page")
  add_custom_command(OUTPUT ${VIEWER_PAGE_OUT}/main.js ${VIEWER_PAGE_OUT}/index.html
    COMMAND ${CMAKE_COMMAND} -E copy ${VIEWER_PAGE_SRC}/main.js ${VIEWER_PAGE_SRC}/test_viewer.mjs ${VIEWER_PAGE_SRC}/browser_support.mjs
            ${VIEWER_PAGE_SRC}/viewer_rate.mjs ${VIEWER_NPM_DIR}
    COMMAND ${VIEWER_NPM_DIR}/node_modules/.bin/esbuild main.js --bundle --minify --format=esm --target=es2020
            --log-level=warning --outfile=${VIEWER_PAGE_OUT}/main.js
    COMMAND ${CMAKE_COMMAND} -E copy ${VIEWER_PAGE_SRC}/index.html ${VIEWER_PAGE_OUT}/index.html
    WORKING_DIRECTORY ${VIEWER_NPM_DIR}
    DEPENDS ${VIEWER_NPM_DIR}/node_modules/.package-lock.json ${VIEWER_PAGE_SRC}/main.js ${VIEWER_PAGE_SRC}/index.html
            ${VIEWER_PAGE_SRC}/test_viewer.mjs ${VIEWER_PAGE_SRC}/browser_support.mjs ${VIEWER_PAGE_SRC}/viewer_rate.mjs
    COMMENT "esbuild: the viewer's page with three.js")
  add_custom_target(fascia_viewer_page ALL DEPENDS ${VIEWER_PAGE_OUT}/main.js ${VIEWER_PAGE_OUT}/index.html)
  message(STATUS "fascia: viewer page ON (${FASCIA_NPM})")

  find_program(FASCIA_CHROMIUM NAMES chromium chromium-browser)
  find_program(FASCIA_NODE node)
  if(FASCIA_BUILD_TESTS AND FASCIA_CHROMIUM AND FASCIA_NODE)
    # The page in a real browser (Debian's chromium, headless, driven by puppeteer-core), served
    # by `fascia view` of this tree.
    add_test(NAME viewer_in_browser COMMAND ${FASCIA_NODE} ${VIEWER_NPM_DIR}/test_viewer.mjs)
    set_tests_properties(viewer_in_browser PROPERTIES TIMEOUT 300
      ENVIRONMENT "FASCIA_CLI=$<TARGET_FILE:fascia_cli>;FASCIA_CHROMIUM=${FASCIA_CHROMIUM};FASCIA_TEST_SCENE=${VIEWER_PAGE_SRC}/organ.yaml")
  elseif(FASCIA_BUILD_TESTS)
    message(STATUS "fascia: no chromium or node: the viewer's browser test is not registered (Debian: chromium)")
  endif()
else()
  message(STATUS "fascia: viewer page OFF (no npm): `fascia view` will say so")
endif()
