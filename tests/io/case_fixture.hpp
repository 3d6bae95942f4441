#pragma once
// A small schema shaped like velarium's, and a helper that writes a case file
// into a fresh folder so messages can be checked for the file name and line.
#include "io/case/load_case.hpp"
#include "io/input_error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace velarium::io::test {

inline Schema makeSchema() {
  Schema schema("Test reference");
  auto& fluid = schema.section("fluid", "Lattice-Boltzmann fluid");
  fluid.real("dx", "m", "cell edge length").required().greaterThan(0);
  fluid.real("viscosity", "m^2/s", "kinematic viscosity").defaultValue(1.5e-5).greaterThan(0);
  fluid.choice("lattice", {"D3Q19", "D3Q27"}, "velocity set").defaultValue("D3Q19");
  fluid.integer("block", "cells", "block edge length").defaultValue(16).atLeast(4).atMost(128);
  fluid.boolean("les", "Smagorinsky LES on").defaultValue(false);
  fluid.vector3("gravity", "m/s^2", "body acceleration").defaultValue({0, 0, -9.81});
  fluid.real("mach", "1", "lattice Mach number (instead of dt)").greaterThan(0).atMost(0.2);
  auto& coupling = schema.section("coupling", "Fluid-structure coupling");
  coupling.real("relaxation", "1", "initial under-relaxation").defaultValue(0.5).greaterThan(0).atMost(1);
  coupling.choice("scheme", {"explicit", "implicit"}, "coupling scheme").defaultValue("implicit");
  auto& geometry = schema.optionalSection("geometry", "Membrane geometry from a file");
  geometry.file("mesh", "surface mesh").required();
  geometry.realList("thickness", "m", "layer thicknesses").defaultValue({0.001}).greaterThan(0).minSize(1);
  auto& output = schema.section("output", "What is written, and how often");
  output.string("name", "run name").defaultValue("run");
  output.real("interval", "s", "time between field outputs").defaultValue(0.1).greaterThan(0);
  auto& monitor = schema.sectionList("monitors", "Quantities recorded in timeseries.csv");
  monitor.string("name", "column name").required();
  auto& probe = monitor.variant("probe", "fluid velocity at a point");
  probe.vector3("at", "m", "probe position").required();
  auto& force = monitor.variant("force", "total force on the membrane");
  force.choice("component", {"x", "y", "z"}, "force component").defaultValue("z");
  return schema;
}

// A fresh folder per test, below the test's working directory.
inline std::filesystem::path freshFolder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::current_path() / "io_case_tmp" /
             (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path writeCase(const std::string& text, const std::string& name = "case.yaml") {
  const auto path = freshFolder() / name;
  std::ofstream(path) << text;
  return path;
}

// The InputError message of `f`, or "" when it did not throw one.
template <class F>
std::string inputError(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace velarium::io::test
