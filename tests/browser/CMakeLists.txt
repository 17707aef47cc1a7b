# Headless Chromium opens the HTML pages pkmfem writes (comparison.html, report.html) and
# fails on any resource that does not load, console error or uncaught exception; screenshots
# stay in the build folder. Registered when Debian's chromium is installed (scripts/install-deps.sh).
find_program(PKM_CHROMIUM chromium PATHS /usr/bin)
if(PKM_CHROMIUM)
  add_test(NAME html_reports_load_in_chromium
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser_check.sh $<TARGET_FILE:pkmfem> ${PROJECT_SOURCE_DIR}
                   ${PKM_CHROMIUM} ${CMAKE_CURRENT_BINARY_DIR}/browser_check)
  set_tests_properties(html_reports_load_in_chromium PROPERTIES LABELS "slow;browser" TIMEOUT 600)
  message(STATUS "Browser check: ${PKM_CHROMIUM}")
else()
  message(STATUS "Browser check: not registered (no chromium: apt-get install chromium, scripts/install-deps.sh)")
endif()
