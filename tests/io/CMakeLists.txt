# Particle files are written collectively, so the writer is tested on 1, 2 and 4 ranks (with one
# rank holding no particles); the CSV writer test runs on rank 0 of the same binary.
sisph_test(test_io SOURCES test_particle_writer.cpp test_csv_writer.cpp temp_dir.cpp
           LIBS sisph::io RANKS 1 2 4 LABELS mpi)
# The particle files of a short run (walls and bodies) against the dataset table of
# docs/output-format.md, on 1 and 2 ranks.
sisph_test(NAME test_io_fields SOURCES test_particle_fields.cpp temp_dir.cpp
           LIBS sisph::config sisph::solver RANKS 1 2 LABELS mpi)
# The text of the progress lines and the start banner, and the schedule and ETA behind them.
sisph_test(NAME test_io_progress SOURCES test_progress.cpp LIBS sisph::io LABELS unit)
