#include "fascia/scene/yaml_document.hpp"

#include <sstream>

#include <yaml-cpp/eventhandler.h>

#include "fascia/scene/scene_loader.hpp"

namespace fascia::scene_detail {

namespace {

/// Records where a document's first node starts, and whether the document is one null.
class DocumentOutline : public YAML::EventHandler {
 public:
  int nodes() const { return m_nodes; }
  bool lone_null() const { return m_nodes == 1 && m_first_is_null; }
  const YAML::Mark& first() const { return m_first; }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, true); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, false); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
    node(mark, false);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark, false);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark, false);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark, bool is_null) {
    if (m_nodes++ == 0) {
      m_first = mark;
      m_first_is_null = is_null;
    }
  }

  int m_nodes = 0;
  bool m_first_is_null = false;
  YAML::Mark m_first;
};

int line_of(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 0; }

[[noreturn]] void syntax_error(const std::string& file_name, const YAML::Mark& mark, const std::string& what) {
  throw_scene_error(SourceLocation{file_name, line_of(mark), ""}, "YAML syntax error: " + what);
}

/// True if the document is yaml-cpp's endless empty document: a lone null at a ','.
bool stuck_at_comma(const DocumentOutline& document, const std::string& text) {
  const int pos = document.first().pos;
  return document.lone_null() && pos >= 0 && static_cast<std::size_t>(pos) < text.size() && text[pos] == ',';
}

[[noreturn]] void stray_comma(const std::string& file_name, const YAML::Mark& mark) {
  syntax_error(file_name, mark,
               "a ',' at column " + std::to_string(mark.column + 1) +
                   " where a value or a key is expected (commas separate the items of [...] and {...} only)");
}

/// Walks the first documents (at most three) without building nodes; throws for an empty text,
/// a stray comma or a second document.
void check_document_outline(const std::string& text, const std::string& file_name) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentOutline first;
  if (!parser.HandleNextDocument(first)) throw_scene_error(SourceLocation{file_name, 0, ""}, "the scene is empty");
  if (stuck_at_comma(first, text)) stray_comma(file_name, first.first());
  DocumentOutline second;
  if (!parser.HandleNextDocument(second)) return;
  if (stuck_at_comma(second, text)) stray_comma(file_name, second.first());
  DocumentOutline third;  // yaml-cpp may hand back one more empty document before it reaches the comma
  if (parser.HandleNextDocument(third) && stuck_at_comma(third, text)) stray_comma(file_name, third.first());
  throw_scene_error(SourceLocation{file_name, line_of(second.first()), ""},
                    "a scene file holds one YAML document; a second one starts here (after a '---' or '...' line)");
}

}  // namespace

YAML::Node parse_single_yaml_document(const std::string& text, const std::string& file_name) {
  try {
    check_document_outline(text, file_name);
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    syntax_error(file_name, e.mark, e.msg);
  }
}

}  // namespace fascia::scene_detail
