// The editor page's files (src/edit/page/: HTML, JS, CSS), embedded into the binary at build time
// (src/edit/embed_page.cmake writes page_files.cpp in the build folder), so an installed `kao`
// serves its page with no path to find.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace kao {

struct PageFile {
    std::string name;        // as in src/edit/page/, e.g. "index.html"
    std::string_view bytes;  // the file's contents, in the binary
};

const std::vector<PageFile>& page_files();
// The named file, or null.
const PageFile* find_page_file(const std::string& name);

}  // namespace kao
