// gl-shader's vertex layout (gl/shader/vertex_layout.h) against what it describes: GlVertex's
// members, laid out by the compiler, and raster.vert's `in` declarations, read from the shader's
// source here: the same names in the same order, each array at most as wide as the shader's
// type (GL fills the rest), integers where the shader reads an integer.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "shader/shader_sources.h"
#include "shader/vertex_layout.h"

using namespace pipediff;

namespace {

struct ShaderInput {
  std::string type, name;
};

// `in TYPE NAME;` at the start of a line, in order, with the layout qualifiers left out.
std::vector<ShaderInput> vertex_inputs(const std::string& source) {
  std::vector<ShaderInput> inputs;
  const std::regex in(R"((?:^|\n)\s*(?:flat\s+)?in\s+(\w+)\s+(\w+)\s*;)");
  for (auto it = std::sregex_iterator(source.begin(), source.end(), in);
       it != std::sregex_iterator(); ++it) {
    inputs.push_back({(*it)[1], (*it)[2]});
  }
  return inputs;
}

int components(const std::string& type) {
  if (type == "float" || type == "int" || type == "uint") return 1;
  if (type.size() == 4 && type.rfind("vec", 0) == 0) return type[3] - '0';
  if (type.size() == 5 && (type.rfind("uvec", 0) == 0 || type.rfind("ivec", 0) == 0))
    return type[4] - '0';
  return 0;
}

}  // namespace

TEST(VertexLayout, NamesTypesAndOrderAreRasterVertsInputs) {
  const std::vector<ShaderInput> inputs = vertex_inputs(shader_sources::raster_vert);
  ASSERT_EQ(inputs.size(), std::size(vertex_attributes));
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const VertexAttribute& attribute = vertex_attributes[k];
    EXPECT_EQ(inputs[k].name, attribute.name) << "location " << k;
    EXPECT_GE(components(inputs[k].type), attribute.size) << attribute.name;
    const bool integer = inputs[k].type[0] == 'u' || inputs[k].type[0] == 'i';
    EXPECT_EQ(integer, attribute.integer) << attribute.name;
  }
}

TEST(VertexLayout, AttributesLieInsideGlVertexInOrderWithoutOverlapping) {
  std::size_t end = 0;
  for (const VertexAttribute& attribute : vertex_attributes) {
    EXPECT_GE(attribute.offset, end) << attribute.name << " overlaps the attribute before it";
    end = attribute.offset + std::size_t(attribute.size) * 4;  // floats and 32-bit integers
    EXPECT_LE(end, sizeof(GlVertex)) << attribute.name;
  }
  // Every byte of GlVertex is some attribute's: a member added without one would be left out.
  std::size_t covered = 0;
  for (const VertexAttribute& attribute : vertex_attributes)
    covered += std::size_t(attribute.size) * 4;
  EXPECT_EQ(covered, sizeof(GlVertex));
}
