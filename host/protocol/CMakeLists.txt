# Samples through their plans: preparations, loading programs, the sample runner, campaigns.
add_library(cohdem_protocol STATIC random_sample.cpp preparation.cpp sample_file.cpp loading_program.cpp sample_run.cpp
            campaign.cpp remaining_estimate.cpp stress_path.cpp)
target_link_libraries(cohdem_protocol PUBLIC cohdem_dynamics cohdem_io PRIVATE fmt::fmt)
target_compile_options(cohdem_protocol PRIVATE ${COHDEM_WARNINGS})
