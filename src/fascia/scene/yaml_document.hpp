#pragma once
/// @file
/// Parsing a scene file's YAML text into its one document (private to the scene loader).

#include <string>

#include <yaml-cpp/yaml.h>

namespace fascia::scene_detail {

/// The one YAML document of `text`; a SceneError "file:line: ..." for a syntax error, an empty
/// text, or a second document.
///
/// Not YAML::LoadAll: in yaml-cpp 0.7 (Debian 12) it never returns, and allocates without bound,
/// when a ',' stands where a block node is expected (the text ",", "a: 1\n,", "!,", "{a: 1},";
/// found by fuzzing, fuzz/regressions/scene/yaml-cpp-*): its parser then hands back an endless
/// run of empty documents, each one a null at that comma, without consuming it (yaml-cpp pull
/// request 1319). So the documents are first walked with a YAML::Parser and an event handler
/// that builds nothing, for at most three documents, which always ends; a document that is a
/// lone null at a ',' is that comma's syntax error. Then YAML::Load builds the nodes of the
/// first document (one pass of the parser: it ends too).
YAML::Node parse_single_yaml_document(const std::string& text, const std::string& file_name);

}  // namespace fascia::scene_detail
