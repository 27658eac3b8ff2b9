// `allgrasp view`: one self-contained HTML page (three.js inlined, the result embedded) that
// draws a grasp result offline: the palm, the fingers as capsules, the object's contacts and
// normals for each solution, for a curve a slider, a play button and a plot of the joint
// angles along its path, and the best configuration and the samples where the result has them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace allgrasp {

// Where Debian's libjs-three puts three.js.
std::string default_three_js_path();

// Checks that a grasp result holds everything the page reads ("hand", "contacts", "solutions",
// the paths of "components", and "best" and "samples" where present); throws InputError naming
// `file` and the field otherwise.
void check_viewer_input(const nlohmann::json& result, const std::string& file);

// The page for a checked result; `three_js` is the text of three.min.js.
std::string viewer_page(const nlohmann::json& result, const std::string& three_js,
                        const std::string& title);

// Reads and checks the result file and three.js (InputError naming the file when either is
// missing or malformed), then builds the page.
std::string viewer_page_from_file(const std::string& result_file, const std::string& three_js_path);

}  // namespace allgrasp
