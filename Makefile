# The two set-up commands are `make run` and `make check`; everything else is a helper.
JOBS ?= 2
BUILD ?= build
ASAN_BUILD ?= build-asan
FUZZ_BUILD ?= build-fuzz
# Executions per fuzz target (`make fuzz`; `make fuzz FUZZ_RUNS=20000` is the smoke run of CI).
FUZZ_RUNS ?= 1000000
CMAKE_FLAGS ?=

.PHONY: deps configure build run check check-asan fuzz bench install-test format clean

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > /dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

# The main job on the built-in default: tighten a trefoil with the default strategy (chosen by
# the library: here a coarse start on every 5th vertex, then doubling back to 150 vertices, SQP
# steps near critical), measure the result and write its HTML report.
RUN_DIR ?= run/trefoil
run: build
	@$(BUILD)/bin/taut tighten builtin:trefoil:150 -o $(RUN_DIR) --force
	@$(BUILD)/bin/taut measure $(RUN_DIR)/final.vect --smooth
	@$(BUILD)/bin/taut report $(RUN_DIR) --force
	@echo "open $(RUN_DIR)/report.html in a browser (also there: summary.json, log.csv, final.vect, final.struts, frames.json)"

check: build
	@cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

check-asan: deps
	@cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DTAUT_SANITIZE=ON -DTAUT_PYTHON=OFF > /dev/null
	@cmake --build $(ASAN_BUILD) -j$(JOBS)
	@# Left out: the slow-labelled tests, the rounded-cube and genus2 scenes (18 min for the cube under ASan; 4-5 s each in make check)
	@# and the two 430-iteration sphere-coil runs of the isotopy-check test (15 min under ASan; 3 s in make check),
	@# the default pipeline on the (2,5) torus knot (30 s in make check) and the kill-and-resume loop, whose
	@# random kills every 0.1-0.6 s leave an ASan build too little progress per round.
	@cd $(ASAN_BUILD) && ctest --output-on-failure -j$(JOBS) -LE slow -E '^(Adsorb\.(RoundedCubeScene|Genus2SceneKeepsItsStrandsApartThroughout|IsotopyCheckRefusesTheStrandPassagesOfThePenaltyAlone)|Pipeline\.NoConvergedRunIsStillFalling|TightenCli\.KilledAgainAndAgainInEveryStageAndResumedEndsLikeTheUninterruptedRun)$$'

# The parsers under libFuzzer with ASan and UBSan (clang): FUZZ_RUNS executions per target from
# the corpus in tests/fuzz/corpus; findings in $(FUZZ_BUILD)/findings (docs/fuzzing.md).
fuzz: deps
	@cmake -S . -B $(FUZZ_BUILD) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTAUT_FUZZ=ON > /dev/null
	@cmake --build $(FUZZ_BUILD) -j$(JOBS)
	@bash scripts/run-fuzz.sh $(FUZZ_BUILD) $(FUZZ_RUNS)

bench: build
	@$(BUILD)/bin/taut_bench

format:
	@clang-format -i $$(git ls-files '*.hpp' '*.cpp')

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD)
