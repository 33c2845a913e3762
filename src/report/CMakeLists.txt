# Report pages: the HTML page and the Markdown summary, from result folders on disk.
auvplan_module(report
  SOURCES model.cpp page_content.cpp page_html.cpp page_markdown.cpp reproduction.cpp suite_content.cpp
  DEPS auvplan_core auvplan_results auvplan_figures
  PRIVATE_DEPS nlohmann_json::nlohmann_json fmt::fmt)
