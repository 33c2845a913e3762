# The report page in a real browser: headless Chromium (Debian's chromium package, installed by
# scripts/setup.sh). Label `browser`; the test fails, not skips, when chromium is missing.
auvplan_test(browser_test SOURCES report_browser_test.cpp DEPS auvplan_app auvplan_render LABELS browser)
