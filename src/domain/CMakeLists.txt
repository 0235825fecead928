# Domain decomposition (Zoltan RCB), particle migration and halos. Zoltan stays a private
# dependency: no public header includes it, so the modules above never see its types.
sisph_module(domain SOURCES domain.cpp DEPENDS sisph::core sisph::scene MPI::MPI_CXX PRIVATE_DEPENDS sisph_zoltan)
