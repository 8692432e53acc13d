# Every tutorial with a validate step is a ctest test: a copy of the case runs its Allrun -test (the coarse variant)
# in the build tree, then its validate step, which fails the test when the result is outside its tolerance.
file(GLOB tutorial_allruns CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tutorials/*/*/Allrun)
set(app_dirs "")
foreach(app genParticles opDictionary waveComponents deltaSphFluid sphSolidFoam vortexPlate fsiCoupled)
  if(TARGET ${app})
    list(APPEND app_dirs "$<TARGET_FILE_DIR:${app}>")
  endif()
endforeach()
list(JOIN app_dirs ":" app_path)

foreach(allrun IN LISTS tutorial_allruns)
  get_filename_component(case_dir ${allrun} DIRECTORY)
  if(NOT EXISTS ${case_dir}/validate)
    continue()
  endif()
  file(RELATIVE_PATH case_name ${CMAKE_SOURCE_DIR}/tutorials ${case_dir})
  add_test(NAME "tutorial: ${case_name}"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial ${case_dir} ${CMAKE_CURRENT_BINARY_DIR}/${case_name})
  set_tests_properties("tutorial: ${case_name}" PROPERTIES LABELS "tutorial;validation"
                       ENVIRONMENT "OCEANPARTICLES_DIR=${CMAKE_SOURCE_DIR};PATH=${app_path}:${CMAKE_SOURCE_DIR}/bin:$ENV{PATH}")
endforeach()

# A tutorial's variant as its own test: tutorial_variant(APP CASE LABEL FOLDER OPTION [COST]) runs
# tutorials/APP/CASE with Allrun OPTION and validate OPTION in the build tree's APP/CASEFOLDER.
function(tutorial_variant app case label folder option)
  if(NOT TARGET ${app})
    return()
  endif()
  set(name "tutorial: ${app}/${case} ${label}")
  add_test(NAME "${name}"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial ${CMAKE_SOURCE_DIR}/tutorials/${app}/${case}
                   ${CMAKE_CURRENT_BINARY_DIR}/${app}/${case}${folder} ${option})
  set_tests_properties("${name}" PROPERTIES LABELS "tutorial;validation"
                       ENVIRONMENT "OCEANPARTICLES_DIR=${CMAKE_SOURCE_DIR};PATH=${app_path}:${CMAKE_SOURCE_DIR}/bin:$ENV{PATH}")
  if(ARGC GREATER 5)
    set_tests_properties("${name}" PROPERTIES COST ${ARGV5})
  endif()
endfunction()

# Variants of heavingPlate, each its own test: validation 4 of the vortex method, the C_D against Keulegan-
# Carpenter's KC^(-1/3) law, KC = 2..20 (about 12 minutes on one core, beside the other tests); and the hard case,
# the plate close under the surface (h/a = 0.5): KC = 20 refused, KC = 1 stable or stopped with a message (seconds);
# and case 3 rolling with shedding (about a minute).
tutorial_variant(vortexPlate heavingPlate "KC sweep" KcSweep -kcSweep 10000)
tutorial_variant(vortexPlate heavingPlate "hard case" HardCase -hardCase 0)
tutorial_variant(vortexPlate heavingPlate "roll with shedding" Roll -roll 1000)
tutorial_variant(vortexPlate heavingPlate "free heave on a spring" Free -free 1000)

# The long set: tests over the 3-minute budget for one test on an idle machine, labelled "long": ./Alltest
# (ctest -LE long) leaves them out, ./Alltest -long runs them. mooredSubmergedBody runs its case and three variants
# (237 s in CI's two lanes on 2026-12-24); heavingPlate's KC sweep five vortex runs to T* = 8 (537 s on one idle
# core, 257 s of it KC = 20).
set_tests_properties("tutorial: deltaSphFluid/mooredSubmergedBody" "tutorial: vortexPlate/heavingPlate KC sweep"
                     PROPERTIES LABELS "tutorial;validation;long")

# irregularWaves needs 30 peak periods of an irregular sea (258 s on one idle thread): it runs on both cores (178 s
# idle on 2026-12-25).
# A high COST starts it first, while both cores are free (ctest otherwise holds a core idle until the other frees).
set_tests_properties("tutorial: deltaSphFluid/irregularWaves" PROPERTIES PROCESSORS 2 COST 20000)
set_property(TEST "tutorial: deltaSphFluid/irregularWaves" APPEND PROPERTY ENVIRONMENT "OP_THREADS=2")

# damBreakImpact's ctest runs H/dx = 40 (the coarsest resolution that meets the P1 criteria its validate asserts;
# 78-80 s on one thread on 2026-12-25): a high COST starts it early, beside irregularWaves' pair of threads.
set_tests_properties("tutorial: deltaSphFluid/damBreakImpact" PROPERTIES COST 10000)

# The wave flume in deep water (kd 2.9, H/L 0.04): issue 17's regular-wave checks at the deep end of its kd range;
# and active absorption in a flume whose far wall reflects everything.
tutorial_variant(deltaSphFluid waveFlume "deep water" Deep -deep)
tutorial_variant(deltaSphFluid waveFlume "active absorption" Absorb -absorb)
# damBreakImpact with no-slip walls, water's viscosity and the SPS closure at its defaults: the energy criterion holds
# (with Dalrymple & Rogers' C_I = 0.0066 it does not: SpsTurbulence.hpp).
tutorial_variant(deltaSphFluid damBreakImpact "no-slip with SPS turbulence" Sps -sps)
# damBreakImpact with Marrone's ghost-node walls (and the repulsion): the energy, mass and wall checks hold.
tutorial_variant(deltaSphFluid damBreakImpact "with Marrone's ghost-node walls" Marrone -marrone)

# An sphSolidFoam run stopped and restarted continues bit for bit (plasticity, contact, adaptive step).
if(TARGET sphSolidFoam)
  add_test(NAME "sphSolidFoam: a restarted run continues bit for bit"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/restartSolid ${CMAKE_CURRENT_BINARY_DIR}/restartSolid)
  set_tests_properties("sphSolidFoam: a restarted run continues bit for bit" PROPERTIES LABELS "tutorial;validation"
                       ENVIRONMENT "OCEANPARTICLES_DIR=${CMAKE_SOURCE_DIR};PATH=${app_path}:${CMAKE_SOURCE_DIR}/bin:$ENV{PATH}")
endif()

# An fsiCoupled run stopped and restarted continues bit for bit (fluid, structure images, solid).
if(TARGET fsiCoupled)
  add_test(NAME "fsiCoupled: a restarted run continues bit for bit"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/restartFsi ${CMAKE_CURRENT_BINARY_DIR}/restartFsi)
  set_tests_properties("fsiCoupled: a restarted run continues bit for bit" PROPERTIES LABELS "tutorial;validation"
                       ENVIRONMENT "OCEANPARTICLES_DIR=${CMAKE_SOURCE_DIR};PATH=${app_path}:${CMAKE_SOURCE_DIR}/bin:$ENV{PATH}")
endif()

# A deltaSphFluid run stopped and restarted continues bit for bit, with every integrator, and with floating bodies.
if(TARGET deltaSphFluid)
  add_test(NAME "deltaSphFluid: a restarted run continues bit for bit"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/restartBitForBit ${CMAKE_SOURCE_DIR}/tutorials/deltaSphFluid/damBreak
                   ${CMAKE_CURRENT_BINARY_DIR}/restartBitForBit)
  set_tests_properties("deltaSphFluid: a restarted run continues bit for bit" PROPERTIES LABELS "tutorial;validation"
                       ENVIRONMENT "OCEANPARTICLES_DIR=${CMAKE_SOURCE_DIR};PATH=${app_path}:${CMAKE_SOURCE_DIR}/bin:$ENV{PATH}")
  add_test(NAME "deltaSphFluid: a restarted run with floating bodies continues bit for bit"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/restartWithBodies ${CMAKE_CURRENT_BINARY_DIR}/restartWithBodies)
  set_tests_properties("deltaSphFluid: a restarted run with floating bodies continues bit for bit" PROPERTIES
                       LABELS "tutorial;validation"
                       ENVIRONMENT "OCEANPARTICLES_DIR=${CMAKE_SOURCE_DIR};PATH=${app_path}:${CMAKE_SOURCE_DIR}/bin:$ENV{PATH}")
  add_test(NAME "deltaSphFluid: a restarted run with an absorbing paddle continues bit for bit"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/restartWithAbsorption ${CMAKE_SOURCE_DIR}/tutorials/deltaSphFluid/waveFlume
                   ${CMAKE_CURRENT_BINARY_DIR}/restartWithAbsorption)
  set_tests_properties("deltaSphFluid: a restarted run with an absorbing paddle continues bit for bit" PROPERTIES
                       LABELS "tutorial;validation"
                       ENVIRONMENT "OCEANPARTICLES_DIR=${CMAKE_SOURCE_DIR};PATH=${app_path}:${CMAKE_SOURCE_DIR}/bin:$ENV{PATH}")
  add_test(NAME "deltaSphFluid: a periodic axis with floating bodies or moving walls is refused"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/periodicRefusals ${CMAKE_CURRENT_BINARY_DIR}/periodicRefusals)
  set_tests_properties("deltaSphFluid: a periodic axis with floating bodies or moving walls is refused" PROPERTIES
                       LABELS "fast"
                       ENVIRONMENT "OCEANPARTICLES_DIR=${CMAKE_SOURCE_DIR};PATH=${app_path}:${CMAKE_SOURCE_DIR}/bin:$ENV{PATH}")
endif()

# docs/keys/ and etc/caseDicts/annotated/ are what the applications' -doc prints from the descriptions in the code.
add_test(NAME "the committed key reference is the one the code describes"
         COMMAND sh ${CMAKE_SOURCE_DIR}/bin/opKeyReference -check)
set_tests_properties("the committed key reference is the one the code describes" PROPERTIES LABELS "fast"
                     ENVIRONMENT "OCEANPARTICLES_DIR=${CMAKE_SOURCE_DIR};PATH=${app_path}:${CMAKE_SOURCE_DIR}/bin:$ENV{PATH}")

# Mutated copies of every tutorial's dictionaries through their applications' -dry-run: each ends cleanly (exit 0, or
# 1 with a message), none crashes or hangs; seeded, the reproducer printed on failure (issue 19).
if(TARGET deltaSphFluid AND TARGET sphSolidFoam AND TARGET fsiCoupled AND TARGET vortexPlate AND TARGET genParticles)
  add_test(NAME "applications: mutated tutorial dictionaries end cleanly in -dry-run"
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzzApplications ${CMAKE_CURRENT_BINARY_DIR}/fuzzApplications
                   -mutations 40 -seed 1)
  set_tests_properties("applications: mutated tutorial dictionaries end cleanly in -dry-run" PROPERTIES
                       LABELS "tutorial;validation"
                       ENVIRONMENT "OCEANPARTICLES_DIR=${CMAKE_SOURCE_DIR};PATH=${app_path}:${CMAKE_SOURCE_DIR}/bin:$ENV{PATH}")
endif()

# Every SPH tutorial case, 100 steps straight against 50 + a restart from latestTime + 50: the last time folders
# equal byte for byte (issue 19).
if(TARGET deltaSphFluid AND TARGET sphSolidFoam AND TARGET fsiCoupled AND TARGET genParticles)
  add_test(NAME "every SPH tutorial restarts bit for bit"
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/restartEveryTutorial ${CMAKE_CURRENT_BINARY_DIR}/restartEveryTutorial
                   -steps 100)
  set_tests_properties("every SPH tutorial restarts bit for bit" PROPERTIES LABELS "tutorial;validation"
                       ENVIRONMENT "OCEANPARTICLES_DIR=${CMAKE_SOURCE_DIR};PATH=${app_path}:${CMAKE_SOURCE_DIR}/bin:$ENV{PATH}")
endif()
