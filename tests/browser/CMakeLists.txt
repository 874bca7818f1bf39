# report.html in a real headless browser (Debian's chromium): report_browser_test.py runs a short
# shipped scenario and checks the page (headless.py drives chromium). Exit status 77, chromium
# missing, is a skip. Release stage only: the page a sanitized build writes is the same, and its run
# would take minutes.
add_test(NAME browser_report
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py"
                 --ridersim "$<TARGET_FILE:ridersim_cli>" --scenarios "${PROJECT_SOURCE_DIR}/scenarios"
                 --out "${CMAKE_CURRENT_BINARY_DIR}/report")
set_tests_properties(browser_report PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900
                     ENVIRONMENT "RIDERSIM_DATA_DIR=${PROJECT_SOURCE_DIR}")

# A study's report.html in the same browser: a two-rider crouch study (one caught, one missed).
add_test(NAME browser_study
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/study_browser_test.py"
                 --ridersim "$<TARGET_FILE:ridersim_cli>" --scenarios "${PROJECT_SOURCE_DIR}/scenarios"
                 --out "${CMAKE_CURRENT_BINARY_DIR}/study")
set_tests_properties(browser_study PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900
                     ENVIRONMENT "RIDERSIM_DATA_DIR=${PROJECT_SOURCE_DIR}")
