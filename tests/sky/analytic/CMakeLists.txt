# Tests of the analytic baseline models (core/sky/analytic). All fast (well under a second each).
skyrender_add_gtest(sky_analytic_tests
  SOURCES shared_conventions_test.cpp
          hoffman_preetham_model_test.cpp
          preetham_model_test.cpp
          nielsen_model_test.cpp
          hosek_wilkie_model_test.cpp
          cie_sky_models_test.cpp
  LIBS sr_sky_analytic)
