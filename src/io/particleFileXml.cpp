// The XML header of a particles.vtp read by expat (see particleFileXml.h).
#include "io/particleFileXml.h"

#include <expat.h>
#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <memory>

namespace sph::io {

[[noreturn]] void bad(const std::string& reason) {
  constexpr std::size_t maxLength = 200;
  std::string line;
  for (const char c : reason) {
    if (static_cast<unsigned char>(c) < 0x20 || c == '\x7f')
      line += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    else
      line += c;
  }
  if (line.size() > maxLength) line = line.substr(0, maxLength - 3) + "...";
  throw BadStructure(line);
}

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

bool allSpace(std::string_view text) {
  return std::all_of(text.begin(), text.end(), isSpace);
}

namespace {

bool isDataElement(std::string_view name) {
  return name == "DataArray" || name == "Array" || name == "Value";
}

// Builds the tree from expat's callbacks. A callback must not throw through expat (C code):
// it keeps the exception, stops the parser, and parse() rethrows it.
class TreeBuilder {
 public:
  TreeBuilder(std::string_view header, bool appended)
      : header_(header), appended_(appended), parser_(XML_ParserCreate(nullptr), XML_ParserFree) {
    if (!parser_) throw std::bad_alloc();
    XML_Parser p = parser_.get();
    XML_SetUserData(p, this);
    XML_SetElementHandler(p, &TreeBuilder::onStart, &TreeBuilder::onEnd);
    XML_SetCharacterDataHandler(p, &TreeBuilder::onText);
    XML_SetStartDoctypeDeclHandler(p, &TreeBuilder::onDoctype);
    XML_SetEntityDeclHandler(p, &TreeBuilder::onEntity);
    XML_SetStartCdataSectionHandler(p, &TreeBuilder::onCdata);
    XML_SetParamEntityParsing(p, XML_PARAM_ENTITY_PARSING_NEVER);
  }

  std::vector<XmlElement> parse() {
    // In pieces: expat takes an int length, and an ascii header can be the whole file.
    constexpr std::size_t piece = 1 << 24;
    for (std::size_t at = 0; at < header_.size(); at += piece) {
      const std::size_t length = std::min(piece, header_.size() - at);
      feed(header_.data() + at, length, false);
    }
    if (!appended_) {
      feed(nullptr, 0, true);  // the whole file: it must be a complete document
      return std::move(elements_);
    }
    // Up to the raw data: the parse must have stopped inside <VTKFile><AppendedData>.
    if (open_.size() != 2 || elements_[open_.back()].name != "AppendedData" ||
        open_.back() + 1 != elements_.size())
      bad("malformed <AppendedData>");
    return std::move(elements_);
  }

 private:
  void feed(const char* bytes, std::size_t length, bool final) {
    const XML_Status status =
        XML_Parse(parser_.get(), bytes, static_cast<int>(length), final ? XML_TRUE : XML_FALSE);
    if (error_) std::rethrow_exception(error_);
    if (status != XML_STATUS_OK) {
      XML_Parser p = parser_.get();
      bad(fmt::format("malformed XML at line {}, column {}: {}", XML_GetCurrentLineNumber(p),
                      XML_GetCurrentColumnNumber(p) + 1, XML_ErrorString(XML_GetErrorCode(p))));
    }
  }

  // Runs a callback's work; an exception stops the parser and waits for parse().
  template <class Work>
  static void guarded(void* self, Work&& work) {
    auto* builder = static_cast<TreeBuilder*>(self);
    if (builder->error_) return;  // expat may call a handler or two after a stop
    try {
      work(*builder);
    } catch (...) {
      builder->error_ = std::current_exception();
      XML_StopParser(builder->parser_.get(), XML_FALSE);
    }
  }

  static void XMLCALL onStart(void* self, const XML_Char* name, const XML_Char** attributes) {
    guarded(self, [&](TreeBuilder& b) { b.start(name, attributes); });
  }
  static void XMLCALL onEnd(void* self, const XML_Char*) {
    guarded(self, [](TreeBuilder& b) { b.open_.pop_back(); });
  }
  static void XMLCALL onText(void* self, const XML_Char*, int) {
    guarded(self, [](TreeBuilder& b) { b.text(); });
  }
  static void XMLCALL onDoctype(void* self, const XML_Char*, const XML_Char*, const XML_Char*,
                                int) {
    guarded(self, [](TreeBuilder&) { bad("DOCTYPE declarations are not allowed"); });
  }
  static void XMLCALL onEntity(void* self, const XML_Char*, int, const XML_Char*, int,
                               const XML_Char*, const XML_Char*, const XML_Char*, const XML_Char*) {
    guarded(self, [](TreeBuilder&) { bad("entity declarations are not allowed"); });
  }
  static void XMLCALL onCdata(void* self) {
    guarded(self, [](TreeBuilder&) { bad("CDATA sections are not allowed"); });
  }

  void start(const XML_Char* name, const XML_Char** attributes) {
    if (!open_.empty() && elements_[open_.back()].name == "AppendedData")
      bad("malformed <AppendedData>");  // the raw data follows its start tag
    XmlElement element;
    element.name = name;
    for (const XML_Char** a = attributes; *a != nullptr; a += 2)
      element.attributes.emplace_back(a[0], a[1]);
    if (element.name == "AppendedData" && open_.size() != 1)
      bad("<AppendedData> is not a child of <VTKFile>");
    const std::size_t index = elements_.size();
    if (!open_.empty()) elements_[open_.back()].children.push_back(index);
    elements_.push_back(std::move(element));
    open_.push_back(index);
    if (open_.size() > 8) bad("XML nested too deeply");
  }

  // Character data, taken as the bytes it came from in the file (expat hands over its text with
  // references expanded and line ends normalised, which VTK's reader does not see).
  void text() {
    XML_Parser p = parser_.get();
    const auto begin = static_cast<std::size_t>(XML_GetCurrentByteIndex(p));
    const auto length = static_cast<std::size_t>(XML_GetCurrentByteCount(p));
    const std::string_view raw = header_.substr(begin, length);
    XmlElement& element = elements_[open_.back()];
    if (element.name == "AppendedData") {
      if (!allSpace(raw)) bad("malformed <AppendedData>");
    } else if (isDataElement(element.name)) {
      // Adjacent pieces (expat splits at line ends and references) are one stretch of text.
      std::vector<std::string_view>& text = element.text;
      if (!text.empty() && text.back().data() + text.back().size() == raw.data())
        text.back() = std::string_view(text.back().data(), text.back().size() + raw.size());
      else
        text.push_back(raw);
    } else if (!allSpace(raw)) {
      bad(fmt::format("text inside <{}>", element.name));
    }
  }

  std::string_view header_;
  bool appended_;
  std::unique_ptr<XML_ParserStruct, decltype(&XML_ParserFree)> parser_;
  std::vector<XmlElement> elements_;
  std::vector<std::size_t> open_;
  std::exception_ptr error_;
};

}  // namespace

std::vector<XmlElement> readXmlHeader(std::string_view header, bool appended) {
  return TreeBuilder(header, appended).parse();
}

}  // namespace sph::io
