# Embeds the GLSL sources as C++ strings at build time.
# cmake -DOUTPUT=file.cpp -DINPUTS="a.glsl|b.vert" -P embed_shaders.cmake
string(REPLACE "|" ";" INPUTS "${INPUTS}")
set(content "// Generated from gl/shaders by gl/embed_shaders.cmake: do not edit.\n")
string(APPEND content "#include \"shader/shader_sources.h\"\n\nnamespace pipediff::shader_sources {\n\n")
foreach(input ${INPUTS})
  file(READ ${input} text)
  get_filename_component(name ${input} NAME)
  string(MAKE_C_IDENTIFIER ${name} id)
  string(APPEND content "const char* const ${id} = R\"glsl(${text})glsl\";\n\n")
endforeach()
string(APPEND content "}  // namespace pipediff::shader_sources\n")
file(WRITE ${OUTPUT} "${content}")
