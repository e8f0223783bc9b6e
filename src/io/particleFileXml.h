#pragma once
// The XML header of a particles.vtp as an element tree, read by expat (doc/design.md section
// 3.4), for the structure check that runs before VTK's reader (particleFileCheck.h). Internal
// to sph::io.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sph::io {

// A fault in the file's structure; the check turns it into an InputError naming the file.
struct BadStructure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws BadStructure. Reasons quote the file (attribute values, tokens), which may hold control
// characters and any length: they are escaped and cut, so that an error stays one readable line.
[[noreturn]] void bad(const std::string& reason);

bool isSpace(char c);
bool allSpace(std::string_view text);

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;  // as expat gives them
  std::vector<std::size_t> children;                            // indices into the tree
  // Character data directly inside (data arrays only): the file's own bytes, references not
  // expanded, as VTK's reader reads them; one view per stretch between comments or children.
  std::vector<std::string_view> text;

  const std::string* attribute(std::string_view key) const {
    for (const auto& [k, v] : attributes)
      if (k == key) return &v;
    return nullptr;
  }
};

// The elements of header, the root first and each after its parent. `appended`: header is
// the file up to the '_' that starts the raw appended data, so it must end inside
// <VTKFile><AppendedData>; otherwise it is the whole file, a complete XML document. DOCTYPE,
// entity declarations and CDATA sections are refused (VTK never writes them, and entity
// expansion is how XML parsers get hurt), as is nesting deeper than 8 levels. The text
// views point into header.
std::vector<XmlElement> readXmlHeader(std::string_view header, bool appended);

}  // namespace sph::io
