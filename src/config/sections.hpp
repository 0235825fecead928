#pragma once
// The readers of the scene's sections, called in build_scene's order, where what a check needs is
// already known (dimension before any vector, the domain before what must lie inside it). A
// section's defaults are its struct's initialisers (sisph/scene/scene.hpp): a reader starts from
// a default-constructed value and replaces what the file gives. Private to src/config.
#include "reader.hpp"

namespace sisph::config {

// read_sections.cpp: the mappings of single values.
void read_domain(const Reader& r, const MapView& root, Scene& s);
void read_fluid(const Reader& r, const MapView& root, Scene& s);
void read_particles(const Reader& r, const MapView& root, Scene& s);
void read_time(const Reader& r, const MapView& root, Scene& s);
void read_pressure(const Reader& r, const MapView& root, Scene& s);
void read_shifting(const Reader& r, const MapView& root, Scene& s);
void read_boundary(const Reader& r, const MapView& root, Scene& s);
void read_coupling(const Reader& r, const MapView& root, Scene& s);
void read_output(const Reader& r, const MapView& root, Scene& s);

// read_contact.cpp: contact materials and pairs; before geometry and bodies, whose `material` names
// one of them (read_material: empty when not given).
void read_contact(const Reader& r, const MapView& root, Scene& s);
std::string read_material(const Reader& r, const MapView& m, const Scene& s);

// read_geometry.cpp: fluid blocks and walls (with their motion).
void read_geometry(const Reader& r, const MapView& root, Scene& s);

// read_bodies.cpp: rigid bodies and probes.
void read_bodies(const Reader& r, const MapView& root, Scene& s);
void read_probes(const Reader& r, const MapView& root, Scene& s);

}  // namespace sisph::config
