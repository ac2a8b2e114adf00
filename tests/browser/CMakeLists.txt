# The browser test of `cuik view`: a viewer written from examples/fourbar, opened in headless
# Chromium (Debian's chromium, software GL) through playwright-core (client/viewer/package.json).
# Always registered: a machine without Chromium or node fails it with the reason.
add_test(NAME ViewerBrowserTest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_browser_test.sh $<TARGET_FILE:cuik>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/viewer_browser_test)
set_tests_properties(ViewerBrowserTest PROPERTIES TIMEOUT 90)
