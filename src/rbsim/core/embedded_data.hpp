#pragma once
// Database files from data/ and the example cases from examples/, compiled into the library by CMake
// (cmake/embed_data.cmake, cmake/embed_examples.cmake) so that the binary runs without installed data files.
namespace rbsim::embedded {
extern const char* const materials_toml;
extern const char* const lubricants_toml;
extern const char* const palmgren_toml;
extern const char* const skf_friction_toml;
extern const char* const iso281_toml;
extern const char* const catalogue_toml;
extern const char* const fits_toml;

struct ExampleFile {
  const char* name;
  const char* text;
};
extern const ExampleFile examples[]; ///< example cases by name (no .toml)
extern const int example_count;
extern const ExampleFile example_files[]; ///< files the examples read (series CSVs), by file name
extern const int example_file_count;
} // namespace rbsim::embedded
