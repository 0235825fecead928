# Contact between rigid bodies and walls (Hertz–Mindlin from exact geometry), a rigid::StateLoad.
sisph_module(contact SOURCES wall_distance.cpp law.cpp probes.cpp contact_load.cpp
             DEPENDS sisph::rigid sisph::boundary)
