# Render-farm tests (label `farm`): the Slurm job-array script of scripts/slurm/ on a one-node
# cluster started on localhost, and the Kubernetes Job manifest of scripts/k8s/ against the Job
# API's fields (the official Python client's models). Exit 77 is a skip (the machine cannot run
# the daemons, or cannot install what they need), never a pass. Not in the sanitizer build: they
# test the schedulers' use of the executable, whose code the other tests run under the sanitizers.
if(SKYRENDER_SANITIZE)
  return()
endif()
add_test(NAME farm_slurm_job_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:skyrender>)
set_tests_properties(farm_slurm_job_array PROPERTIES LABELS farm SKIP_RETURN_CODE 77
                     TIMEOUT 400)
add_test(NAME farm_k8s_indexed_job COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/k8s_test.sh)
set_tests_properties(farm_k8s_indexed_job PROPERTIES LABELS farm SKIP_RETURN_CODE 77 TIMEOUT 300)
