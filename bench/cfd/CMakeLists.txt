# CFD-DEM: the Figure 1 chart of a finished sweep run (needs the headless renderer, i.e.
# -DBEDLAB_WITH_VIEWS=ON). The timing benchmark itself is `bedlab-cli bench cfd`
# (app/cli/cmd_bench_cfd.cpp); the full Table 1 sweep is run by sweep.sh.
if(TARGET bedlab_headless)
  add_executable(bedlab-cfd-figure1 cfd_figure1.cpp)
  target_link_libraries(bedlab-cfd-figure1 PRIVATE bedlab_core bedlab_headless)
  target_compile_options(bedlab-cfd-figure1 PRIVATE -Wall -Wextra)
endif()

# Whether a CFD-DEM bed above U_mf keeps moving (kinetic energy, dP fluctuation, solid-fraction
# profile): the narrow-bed freeze study (docs/models/cfd-dem.md, docs/validation.md "CFD-DEM").
add_executable(bedlab-cfd-freeze freeze_study.cpp)
target_link_libraries(bedlab-cfd-freeze PRIVATE bedlab_engine)
target_compile_options(bedlab-cfd-freeze PRIVATE -Wall -Wextra)
