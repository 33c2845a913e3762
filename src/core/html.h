// SPDX-License-Identifier: MIT
// The two pieces of HTML every page of the tool needs (the report page and compare's page).
#pragma once

#include <string>
#include <string_view>

namespace auvplan {

/// Escapes text for HTML element content and double-quoted attribute values (& < > " ').
std::string html_escape(std::string_view text);

/// A relative path as an href/src value: each segment percent-encoded where it holds anything but
/// [A-Za-z0-9._~-], segments joined by '/'. "paper exp1/a b.png" → "paper%20exp1/a%20b.png".
std::string url_path(std::string_view relative_path);

}  // namespace auvplan
