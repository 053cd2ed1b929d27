# Render-farm tests (label `farm`): the Slurm job-array script of scripts/slurm/ on a one-node
# cluster started on localhost, and the Kubernetes Job manifest of scripts/k8s/ against the Job API
# fields. Exit 77 is a skip (the machine cannot run the daemons, or cannot install them), never a
# pass. Not in the sanitizer build: they test the scheduler's use of the executable, whose code
# the other tests run under the sanitizers.
if(SKYRENDER_SANITIZE)
  return()
endif()
add_test(NAME farm_slurm_job_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:skyrender>)
set_tests_properties(farm_slurm_job_array PROPERTIES LABELS farm SKIP_RETURN_CODE 77
                     TIMEOUT 400)
