// The structure check of a particles.vtp before VTK reads it (see particleFileCheck.h).
#include "io/particleFileCheck.h"

#include <fmt/format.h>
#include <vtkDataCompressor.h>
#include <vtkLZ4DataCompressor.h>
#include <vtkLZMADataCompressor.h>
#include <vtkSmartPointer.h>
#include <vtkZLibDataCompressor.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <map>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "io/particleFileXml.h"

namespace sph::io {

std::string readError(const std::filesystem::path& file, const std::string& what) {
  return fmt::format("'{}': {}", file.string(), what);
}

std::string corruptError(const std::filesystem::path& file, const std::string& reason) {
  return readError(file, fmt::format("corrupt or truncated VTK file ({})", reason));
}

namespace {

std::string_view trim(std::string_view text) {
  while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
  return text;
}

std::int64_t parseCount(std::string_view value, const std::string& what, std::int64_t limit) {
  value = trim(value);
  std::int64_t result = -1;
  auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), result);
  if (error != std::errc() || end != value.data() + value.size() || result < 0)
    bad(fmt::format("{} is '{}', not a count", what, value));
  if (result > limit) bad(fmt::format("{} is {}, more than the file can hold", what, result));
  return result;
}

int typeSize(std::string_view type) {
  static constexpr std::pair<std::string_view, int> sizes[] = {
      {"Int8", 1},  {"UInt8", 1},  {"Int16", 2},   {"UInt16", 2},  {"Int32", 4}, {"UInt32", 4},
      {"Int64", 8}, {"UInt64", 8}, {"Float32", 4}, {"Float64", 8}, {"String", 1}};
  for (const auto& [name, size] : sizes)
    if (name == type) return size;
  return 0;
}

// What the layout says about one data array; the values are checked against the bytes later.
struct ArrayLayout {
  std::string where;  // "point array 'density'"
  std::string_view type;
  int size = 0;                 // bytes per value
  std::int64_t values;          // tuples x components, -1 where the header does not say
  std::int64_t offset = -1;     // into the appended data; -1: ascii
  std::int64_t count = -1;      // values actually stored (ascii tokens, block bytes / size)
  std::int64_t lastValue = -1;  // last integer value, where it was read (cell offsets)
  // Appended block geometry (file offsets), filled by the block check.
  std::int64_t dataBegin = 0;
  std::vector<std::uint64_t> packedSizes;  // compressed: bytes of each block
  std::uint64_t blockSize = 0, lastBlockSize = 0, bytes = 0;
};

class LayoutCheck {
 public:
  LayoutCheck(const std::vector<XmlElement>& elements, std::int64_t fileSize)
      : elements_(elements), fileSize_(fileSize) {}

  void run() {
    const XmlElement& root = elements_.at(0);
    if (root.name != "VTKFile")
      bad(fmt::format("root element <{}>, expected <VTKFile>", root.name));
    const std::string* type = root.attribute("type");
    if (type == nullptr || *type != "PolyData")
      bad(fmt::format("VTKFile type is '{}', expected 'PolyData'", type ? *type : "(none)"));
    if (auto* order = root.attribute("byte_order")) {
      if (*order != "LittleEndian" && *order != "BigEndian")
        bad(fmt::format("byte_order '{}'", *order));
      bigEndian = *order == "BigEndian";
    }
    if (auto* header = root.attribute("header_type")) {
      if (*header != "UInt32" && *header != "UInt64") bad(fmt::format("header_type '{}'", *header));
      headerBytes = *header == "UInt64" ? 8 : 4;
    }
    if (auto* name = root.attribute("compressor")) {
      // Ratio bounds: zlib cannot compress better than about 1032:1, LZ4 255:1.
      if (*name == "vtkZLibDataCompressor") {
        compressor = vtkSmartPointer<vtkZLibDataCompressor>::New();
        maxRatio = 1100;
      } else if (*name == "vtkLZ4DataCompressor") {
        compressor = vtkSmartPointer<vtkLZ4DataCompressor>::New();
        maxRatio = 300;
      } else if (*name == "vtkLZMADataCompressor") {
        compressor = vtkSmartPointer<vtkLZMADataCompressor>::New();
        maxRatio = 20000;
      } else {
        bad(fmt::format("unknown compressor '{}'", *name));
      }
      compressed = true;
    }

    int polyData = 0;
    for (std::size_t c : root.children) {
      const XmlElement& child = elements_[c];
      if (child.name == "PolyData") {
        if (++polyData > 1) bad("more than one <PolyData>");
        if (appended) bad("<PolyData> after <AppendedData>");
        checkPolyData(child);
      } else if (child.name == "AppendedData") {
        const std::string* encoding = child.attribute("encoding");
        if (encoding == nullptr || *encoding != "raw")
          bad("appended data is not raw (base64 encoding is not supported)");
        appended = true;
      } else {
        bad(fmt::format("unexpected <{}> in <VTKFile>", child.name));
      }
    }
    if (polyData == 0) bad("no <PolyData> element");
    for (const ArrayLayout& array : arrays)
      if (array.offset >= 0 && !appended)
        bad(fmt::format("{} is appended, but there is no <AppendedData>", array.where));
  }

  bool bigEndian = false;
  int headerBytes = 4;
  bool compressed = false;
  std::int64_t maxRatio = 1;
  vtkSmartPointer<vtkDataCompressor> compressor;
  bool appended = false;
  std::vector<ArrayLayout> arrays;
  // Index pairs (offsets, connectivity) into `arrays`, one per cell block.
  std::vector<std::pair<std::size_t, std::size_t>> cellArrays;

 private:
  const XmlElement& child(std::size_t index) const { return elements_[index]; }

  void checkPolyData(const XmlElement& polyData) {
    int fieldData = 0;
    for (std::size_t c : polyData.children) {
      const XmlElement& element = child(c);
      if (element.name == "FieldData") {
        if (++fieldData > 1) bad("more than one <FieldData>");
        for (std::size_t a : element.children) checkArray(child(a), "field data", -1, true);
      } else if (element.name == "Piece") {
        checkPiece(element);
      } else {
        bad(fmt::format("unexpected <{}> in <PolyData>", element.name));
      }
    }
  }

  void checkPiece(const XmlElement& piece) {
    auto count = [&](const char* name) -> std::int64_t {
      const std::string* value = piece.attribute(name);
      return value ? parseCount(*value, name, fileSize_) : 0;
    };
    if (!piece.attribute("NumberOfPoints")) bad("<Piece> without NumberOfPoints");
    const std::int64_t points = count("NumberOfPoints");
    std::int64_t cells = 0;
    std::map<std::string_view, std::int64_t> cellCounts;
    for (const char* kind : {"Verts", "Lines", "Strips", "Polys"}) {
      const std::int64_t n = count(fmt::format("NumberOf{}", kind).c_str());
      cellCounts[kind] = n;
      cells += n;
    }
    std::map<std::string_view, int> seen;
    for (std::size_t c : piece.children) {
      const XmlElement& element = child(c);
      if (++seen[element.name] > 1) bad(fmt::format("more than one <{}> in <Piece>", element.name));
      if (element.name == "PointData" || element.name == "CellData") {
        const bool pointData = element.name == "PointData";
        for (std::size_t a : element.children)
          checkArray(child(a), pointData ? "point array" : "cell array", pointData ? points : cells,
                     false);
      } else if (element.name == "Points") {
        if (element.children.size() != 1) bad("<Points> must hold one DataArray");
        const std::size_t a = checkArray(child(element.children[0]), "points", points, false);
        if (arrays[a].values != 3 * points) bad("points must have 3 components");
      } else if (cellCounts.contains(element.name)) {
        checkCells(element, cellCounts[element.name]);
      } else {
        bad(fmt::format("unexpected <{}> in <Piece>", element.name));
      }
    }
    if (points > 0 && !seen.contains("Points")) bad("<Piece> without <Points>");
    for (const auto& [kind, n] : cellCounts)
      if (n > 0 && !seen.contains(kind)) bad(fmt::format("<Piece> without <{}>", kind));
  }

  void checkCells(const XmlElement& cells, std::int64_t count) {
    std::int64_t offsets = -1, connectivity = -1;
    for (std::size_t c : cells.children) {
      const XmlElement& element = child(c);
      const std::string* name = element.attribute("Name");
      const std::string what = fmt::format("{} array", cells.name);
      if (name && *name == "offsets" && offsets < 0)
        offsets = static_cast<std::int64_t>(checkArray(element, what, count, false));
      else if (name && *name == "connectivity" && connectivity < 0)
        connectivity = static_cast<std::int64_t>(checkArray(element, what, -1, false));
      else
        bad(fmt::format("unexpected array in <{}>", cells.name));
    }
    if (count == 0) return;
    if (offsets < 0 || connectivity < 0)
      bad(fmt::format("<{}> needs 'offsets' and 'connectivity' arrays", cells.name));
    for (std::int64_t index : {offsets, connectivity}) {
      const ArrayLayout& array = arrays[static_cast<std::size_t>(index)];
      if (array.type.starts_with("Float") || array.type == "String")
        bad(fmt::format("{} must have an integer type", array.where));
    }
    cellArrays.emplace_back(static_cast<std::size_t>(offsets),
                            static_cast<std::size_t>(connectivity));
  }

  // Checks one DataArray/Array element and records its layout; returns its index in `arrays`.
  std::size_t checkArray(const XmlElement& element, const std::string& context, std::int64_t tuples,
                         bool tuplesRequired) {
    const std::string* name = element.attribute("Name");
    ArrayLayout array;
    array.where = name ? fmt::format("{} '{}'", context, *name) : context;
    if (element.name != "DataArray" && element.name != "Array")
      bad(fmt::format("unexpected <{}> among the {}", element.name, context));
    if (name == nullptr && context != "points") bad(fmt::format("{} without a Name", context));
    const std::string* type = element.attribute("type");
    if (type == nullptr) bad(fmt::format("{} has no type", array.where));
    array.type = *type;
    array.size = typeSize(*type);
    if (array.size == 0) bad(fmt::format("{} has unknown type '{}'", array.where, *type));
    if ((*type == "String") != (element.name == "Array"))
      bad(fmt::format("{}: type '{}' in <{}>", array.where, *type, element.name));

    std::int64_t components = 1;
    if (auto* value = element.attribute("NumberOfComponents"))
      components = parseCount(*value, array.where + " NumberOfComponents", 1024);
    if (components < 1) bad(fmt::format("{} has no components", array.where));
    if (auto* value = element.attribute("NumberOfTuples")) {
      const std::int64_t stated = parseCount(*value, array.where + " NumberOfTuples", fileSize_);
      if (tuples >= 0 && stated != tuples)
        bad(fmt::format("{} has {} tuples, expected {}", array.where, stated, tuples));
      tuples = stated;
    } else if (tuplesRequired) {
      bad(fmt::format("{} has no NumberOfTuples", array.where));
    }
    array.values = tuples >= 0 ? tuples * components : -1;
    // Every value takes at least one byte (or digit) unless compressed.
    if (!compressed && array.values > fileSize_)
      bad(fmt::format("{} claims {} values, more than the file can hold", array.where,
                      array.values));

    const std::string* format = element.attribute("format");
    if (format == nullptr) bad(fmt::format("{} has no format", array.where));
    if (*format == "appended") {
      const std::string* offset = element.attribute("offset");
      if (offset == nullptr) bad(fmt::format("{} has no offset", array.where));
      array.offset = parseCount(*offset, array.where + " offset", fileSize_);
      for (std::string_view text : element.text)
        if (!allSpace(text)) bad(fmt::format("{} is appended but has inline data", array.where));
    } else if (*format == "ascii") {
      countTokens(element, array);
    } else if (*format == "binary") {
      bad(fmt::format("{} is base64 inline binary, which is not supported", array.where));
    } else {
      bad(fmt::format("{} has unknown format '{}'", array.where, *format));
    }

    for (std::size_t c : element.children) checkInformationKey(child(c), array.where);
    arrays.push_back(std::move(array));
    return arrays.size() - 1;
  }

  void countTokens(const XmlElement& element, ArrayLayout& array) const {
    const bool strings = array.type == "String";
    std::int64_t tokens = 0, zeros = 0, value = -1;
    for (std::string_view text : element.text) {
      std::size_t i = 0;
      while (i < text.size()) {
        while (i < text.size() && isSpace(text[i])) ++i;
        const std::size_t start = i;
        while (i < text.size() && !isSpace(text[i])) ++i;
        if (i == start) continue;
        ++tokens;
        const std::string_view token = text.substr(start, i - start);
        auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
        if (error != std::errc() || end != token.data() + token.size()) value = -1;
        if (!strings) continue;
        // Strings are written as character codes, each string ended by a 0. VTK stores one
        // string per 0 without checking that there is room for it, so count them as VTK would.
        if (error != std::errc() || end != token.data() + token.size() || value < -128 ||
            value > 255)
          bad(fmt::format("{} holds '{}', not a character code", array.where, token));
        zeros += value == 0;
      }
    }
    array.count = tokens;
    if (strings) {
      if (zeros != array.values || (tokens > 0 && value != 0))
        bad(fmt::format("{} holds {} strings, expected {}", array.where, zeros, array.values));
      return;
    }
    if (array.values >= 0 && tokens != array.values)
      bad(fmt::format("{} has {} values, expected {}", array.where, tokens, array.values));
    array.lastValue = value;  // the cell offsets' end, -1 if not an integer
  }

  void checkInformationKey(const XmlElement& key, const std::string& where) const {
    if (key.name != "InformationKey" || !key.attribute("name") || !key.attribute("location"))
      bad(fmt::format("unexpected <{}> in {}", key.name, where));
    std::int64_t length = 1024;
    if (auto* value = key.attribute("length"))
      length = parseCount(*value, where + " key length", 1024);
    for (std::size_t c : key.children) {
      const XmlElement& value = child(c);
      if (value.name != "Value" || !value.children.empty())
        bad(fmt::format("unexpected <{}> in an InformationKey of {}", value.name, where));
      if (auto* index = value.attribute("index"))
        if (parseCount(*index, where + " key index", 1024) >= length)
          bad(fmt::format("InformationKey index out of range in {}", where));
    }
  }

  const std::vector<XmlElement>& elements_;
  std::int64_t fileSize_;
};

class ParticleFileCheck {
 public:
  explicit ParticleFileCheck(const std::filesystem::path& file) : file_(file) {}

  void run() {
    std::error_code ec;
    const auto status = std::filesystem::status(file_, ec);
    if (ec || !std::filesystem::exists(status))
      throw InputError(fmt::format("cannot read particle file '{}': no such file", file_.string()));
    if (!std::filesystem::is_regular_file(status))
      throw InputError(
          fmt::format("cannot read particle file '{}': not a regular file", file_.string()));
    in_.open(file_, std::ios::binary);
    if (!in_)
      throw InputError(fmt::format("cannot read particle file '{}': {}", file_.string(),
                                   std::generic_category().message(errno)));
    in_.seekg(0, std::ios::end);
    size_ = static_cast<std::int64_t>(in_.tellg());
    try {
      check();
    } catch (const BadStructure& error) {
      throw InputError(corruptError(file_, error.what()));
    }
  }

 private:
  std::string readAt(std::int64_t offset, std::int64_t length) {
    if (offset < 0 || length < 0 || offset + length > size_) bad("read past the end of the file");
    std::string bytes(static_cast<std::size_t>(length), '\0');
    in_.clear();
    in_.seekg(offset);
    in_.read(bytes.data(), length);
    if (in_.gcount() != length) bad("read error");
    return bytes;
  }

  std::uint64_t word(std::string_view raw) const {
    std::uint64_t value = 0;
    const std::size_t n = raw.size();
    for (std::size_t i = 0; i < n; ++i)
      value = value << 8 | static_cast<unsigned char>(raw[bigEndian_ ? i : n - 1 - i]);
    return value;
  }

  std::uint64_t wordAt(std::int64_t offset, std::int64_t bytes) {
    return word(readAt(offset, bytes));
  }

  void check() {
    if (size_ <= 0) bad("empty file");

    // The header: everything before the raw appended data, or the whole file.
    std::string header;
    std::size_t marker = std::string::npos;
    constexpr std::int64_t chunk = 1 << 20;
    for (std::int64_t done = 0; done < size_ && marker == std::string::npos;) {
      const std::int64_t length = std::min(chunk, size_ - done);
      header += readAt(done, length);
      done += length;
      if (auto tag = header.find("<AppendedData"); tag != std::string::npos)
        if (auto close = header.find('>', tag); close != std::string::npos) {
          marker = header.find_first_not_of(" \t\r\n", close + 1);
          if (marker != std::string::npos && header[marker] != '_')
            bad("appended data does not start with '_'");
        }
    }
    const bool appended = marker != std::string::npos;
    const std::int64_t dataStart = appended ? static_cast<std::int64_t>(marker) + 1 : 0;
    if (appended) header.resize(marker);

    std::string_view start = header;
    if (start.starts_with("\xEF\xBB\xBF")) start.remove_prefix(3);
    start = trim(start);
    if (!start.starts_with("<?xml") && !start.starts_with("<VTKFile") && !start.starts_with("<!--"))
      bad("not a VTK XML file");

    // The end: "</AppendedData> </VTKFile>" after raw data. A file cut short lacks it, and VTK
    // never reads that far, so this is where a truncated file shows.
    std::int64_t dataEnd = size_;
    {
      const std::int64_t tailLength = std::min<std::int64_t>(size_ - dataStart, 256);
      const std::string tail = readAt(size_ - tailLength, tailLength);
      std::string_view rest = tail;
      while (!rest.empty() && isSpace(rest.back())) rest.remove_suffix(1);
      if (!rest.ends_with("</VTKFile>")) bad("missing </VTKFile> at the end");
      if (appended) {
        rest.remove_suffix(std::string_view("</VTKFile>").size());
        while (!rest.empty() && isSpace(rest.back())) rest.remove_suffix(1);
        if (!rest.ends_with("</AppendedData>")) bad("missing </AppendedData> at the end");
        rest.remove_suffix(std::string_view("</AppendedData>").size());
        // Not trimmed further: the last data bytes may well be whitespace characters.
        dataEnd = size_ - tailLength + static_cast<std::int64_t>(rest.size());
      }
    }

    const std::vector<XmlElement> elements = readXmlHeader(header, appended);
    LayoutCheck layout(elements, size_);
    layout.run();
    if (layout.appended != appended) bad("malformed <AppendedData>");
    bigEndian_ = layout.bigEndian;

    for (ArrayLayout& array : layout.arrays) {
      if (array.offset < 0) continue;
      checkBlock(array, layout, dataStart, dataEnd);
      // VTK stores one string per 0 byte without checking that there is room for it.
      if (array.type == "String") {
        const std::string bytes = blockBytes(array, layout, 0, array.bytes);
        const auto zeros = std::count(bytes.begin(), bytes.end(), '\0');
        if (zeros != array.values || (!bytes.empty() && bytes.back() != '\0'))
          bad(fmt::format("{} holds {} strings, expected {}", array.where, zeros, array.values));
      }
    }

    // VTK sizes the connectivity by the last cell offset before it reads it.
    for (const auto& [o, c] : layout.cellArrays) {
      ArrayLayout& offsets = layout.arrays[o];
      const ArrayLayout& connectivity = layout.arrays[c];
      if (offsets.values == 0) continue;
      if (offsets.offset >= 0) {
        const auto size = static_cast<std::uint64_t>(offsets.size);
        const std::uint64_t raw = word(blockBytes(offsets, layout, offsets.bytes - size, size));
        const bool negative = offsets.type.starts_with("Int") && (raw >> (8 * size - 1) & 1);
        offsets.lastValue = negative ? -1 : static_cast<std::int64_t>(raw);
      }
      if (offsets.lastValue != connectivity.count)
        bad(fmt::format("{} ends at {} but the connectivity holds {} values", offsets.where,
                        offsets.lastValue, connectivity.count));
    }
  }

  // The block of one appended array: [bytes][data] raw, or [blocks][block size][last block size]
  // [compressed size of each block][data] compressed. Every byte must lie inside the appended
  // data, and the size must be what the header promises.
  void checkBlock(ArrayLayout& array, const LayoutCheck& layout, std::int64_t dataStart,
                  std::int64_t dataEnd) {
    const std::int64_t h = layout.headerBytes;
    const std::int64_t begin = dataStart + array.offset;
    const std::int64_t room = dataEnd - begin;
    auto past = [&] { bad(fmt::format("{} runs past the end of the data", array.where)); };
    if (!layout.compressed) {
      if (room < h) past();
      array.bytes = wordAt(begin, h);
      if (array.bytes > static_cast<std::uint64_t>(room - h)) past();
      array.dataBegin = begin + h;
    } else {
      if (room < 3 * h) past();
      const std::uint64_t blocks = wordAt(begin, h);
      array.blockSize = wordAt(begin + h, h);
      array.lastBlockSize = wordAt(begin + 2 * h, h);
      if (blocks > static_cast<std::uint64_t>(room / h - 3)) past();
      if (array.lastBlockSize > array.blockSize || array.blockSize > (std::uint64_t(1) << 32) ||
          (blocks > 0 && array.blockSize == 0))
        bad(fmt::format("{} has a bad compression header", array.where));
      const std::string sizes = readAt(begin + 3 * h, static_cast<std::int64_t>(blocks) * h);
      array.dataBegin = begin + (3 + static_cast<std::int64_t>(blocks)) * h;
      std::uint64_t packed = 0;
      for (std::uint64_t b = 0; b < blocks; ++b) {
        const std::uint64_t size = word(std::string_view(sizes).substr(
            static_cast<std::size_t>(b * h), static_cast<std::size_t>(h)));
        if (size > static_cast<std::uint64_t>(room)) past();
        packed += size;
        array.packedSizes.push_back(size);
      }
      if (packed > static_cast<std::uint64_t>(dataEnd - array.dataBegin)) past();
      if (blocks > 1 && blocks - 1 > (std::uint64_t(1) << 62) / array.blockSize)
        bad(fmt::format("{} has a bad compression header", array.where));
      array.bytes = blocks == 0
                        ? 0
                        : (blocks - 1) * array.blockSize +
                              (array.lastBlockSize != 0 ? array.lastBlockSize : array.blockSize);
      if (array.bytes > packed * static_cast<std::uint64_t>(layout.maxRatio) + array.blockSize)
        bad(fmt::format("{} has a bad compression header", array.where));
    }
    if (array.values >= 0 && array.type != "String" &&
        array.bytes !=
            static_cast<std::uint64_t>(array.values) * static_cast<std::uint64_t>(array.size))
      bad(fmt::format(
          "{} holds {} bytes, expected {}", array.where, array.bytes,
          static_cast<std::uint64_t>(array.values) * static_cast<std::uint64_t>(array.size)));
    if (array.bytes % static_cast<std::uint64_t>(array.size) != 0)
      bad(fmt::format("{} holds a partial value", array.where));
    array.count = static_cast<std::int64_t>(array.bytes / static_cast<std::uint64_t>(array.size));
  }

  // Bytes [from, from + length) of an array's (uncompressed) data.
  std::string blockBytes(const ArrayLayout& array, const LayoutCheck& layout, std::uint64_t from,
                         std::uint64_t length) {
    if (!layout.compressed)
      return readAt(array.dataBegin + static_cast<std::int64_t>(from),
                    static_cast<std::int64_t>(length));
    std::string result;
    std::int64_t packedAt = array.dataBegin;
    const std::size_t blocks = array.packedSizes.size();
    for (std::size_t b = 0; b < blocks && result.size() < length; ++b) {
      const std::uint64_t blockBegin = b * array.blockSize;
      const std::uint64_t size =
          b + 1 == blocks && array.lastBlockSize != 0 ? array.lastBlockSize : array.blockSize;
      const auto packedSize = static_cast<std::int64_t>(array.packedSizes[b]);
      if (blockBegin + size > from) {
        const std::string packed = readAt(packedAt, packedSize);
        std::string block(size, '\0');
        const std::size_t unpacked = layout.compressor->Uncompress(
            reinterpret_cast<const unsigned char*>(packed.data()), packed.size(),
            reinterpret_cast<unsigned char*>(block.data()), block.size());
        if (unpacked != size) bad(fmt::format("{} does not decompress", array.where));
        const std::uint64_t skip = from > blockBegin ? from - blockBegin : 0;
        result.append(block, skip, std::min<std::uint64_t>(size - skip, length - result.size()));
      }
      packedAt += packedSize;
    }
    if (result.size() != length) bad(fmt::format("{} is short", array.where));
    return result;
  }

  const std::filesystem::path& file_;
  std::ifstream in_;
  std::int64_t size_ = 0;
  bool bigEndian_ = false;
};

}  // namespace

void checkParticleFile(const std::filesystem::path& file) {
  ParticleFileCheck(file).run();
}

}  // namespace sph::io
