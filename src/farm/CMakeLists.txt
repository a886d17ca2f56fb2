# The render farm (docs/farm.md): `animconv farm submit|status|wait` on Slurm, beside the CLI.
animconv_library(farm
  SOURCES process.cpp chunks.cpp farm_run.cpp task_state.cpp job_scripts.cpp slurm.cpp submit.cpp run_status.cpp
          watch.cpp farm_command.cpp
  DEPS animconv::core animconv::scene animconv::render animconv::video CLI11::CLI11 fmt::fmt)
