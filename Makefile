# choreo: choreography files in, one POV-Ray scene per frame out.
#
#   make            build build/choreo
#   make test       unit, golden, bad input, POV-Ray, faults, hostile input, render and Slurm tests
#   make check T=NAME   only the cases named NAME (a glob) of make check
#   make demo       the demo vignettes choreos/walk.yaml and bench.yaml, rendered
#   make demo-blur  12 frames of the walk demo with motion blur (8 samples a frame)
#   make mocap      CMU's take 131_01 imported (choreo import) and rendered
#   make render     CHOREOGRAPHY=... rendered to PNGs by tools/choreo-render
#   make bench      the performance ratios, written to BENCH.md
#   make golden     rewrite golden/ on purpose (read the diff before committing)
#   make asan       the test suite under AddressSanitizer + UBSan
#   make valgrind   the examples and bad inputs under valgrind
#   make fuzz       libFuzzer over the loader, the writer and the BVH import
#                   (FUZZ_SECONDS=300 each)
#   make install    PREFIX=/usr/local

VERSION := 0.1.0
PREFIX ?= /usr/local
CC ?= cc
BUILD ?= build

WARNINGS := -Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes \
	-Wdouble-promotion -Wvla -Wformat-nonliteral
ifeq ($(CI),true)
WARNINGS += -Werror
endif
OPT ?= -O2 -g
SHAPES_DIR := $(PREFIX)/share/choreo/shapes
MAN_DIR := $(PREFIX)/share/man
COMPLETION_DIR := $(PREFIX)/share/bash-completion/completions
CPPFLAGS += -DCHOREO_VERSION='"$(VERSION)"' -DCHOREO_SHAPES_DIR='"$(SHAPES_DIR)"'
CFLAGS += -std=c11 -D_POSIX_C_SOURCE=200809L $(OPT) $(WARNINGS) -ffp-contract=off -MMD -MP
LDLIBS += -lyaml -lm

# Floating point must be IEEE: the scene text is promised byte for byte.
UNSAFE_MATH := fast-math Ofast unsafe-math associative-math reciprocal-math finite-math
ifneq (,$(strip $(foreach f,$(UNSAFE_MATH),$(findstring $(f),$(CC) $(CFLAGS) $(OPT)))))
$(error choreo refuses -ffast-math and its parts: its output must be the same bytes everywhere)
endif

# Every floor below the commands (base/, the model, load/, eval/, emit/,
# import/, diff/, check/), then main.c and the commands it dispatches to.
LIB_SRC := $(wildcard generator/base/*.c) generator/model.c \
	$(wildcard generator/load/*.c) $(wildcard generator/eval/*.c) \
	$(wildcard generator/emit/*.c) $(wildcard generator/import/*.c) \
	$(wildcard generator/diff/*.c) $(wildcard generator/check/*.c)
LIB_OBJ := $(LIB_SRC:%.c=$(BUILD)/%.o)
# main.c and the subcommands it dispatches to (generator/cmd_*.c)
MAIN_OBJ := $(BUILD)/generator/main.o $(patsubst %.c,$(BUILD)/%.o,$(wildcard generator/cmd_*.c))

UNIT_SRC := $(wildcard tests/unit/test_*.c)
UNIT_BIN := $(UNIT_SRC:tests/unit/%.c=$(BUILD)/tests/%)

.PHONY: demo-blur
.PHONY: all check check-unit check-golden check-bad check-format check-layering format test valgrind golden demo mocap render check-render bench asan fuzz install clean deps

all: $(BUILD)/choreo $(BUILD)/choreo-mean

$(BUILD)/choreo: $(MAIN_OBJ) $(BUILD)/libchoreo.a
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

# Motion blur's averaging of a frame's samples (choreo-render runs it): PNGs
# through libpng.
MEAN_OBJ := $(BUILD)/tools/mean/choreo-mean.o $(BUILD)/tools/mean/mean.o
$(BUILD)/choreo-mean: $(MEAN_OBJ) $(BUILD)/libchoreo.a
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $^ -lpng -lz

$(BUILD)/libchoreo.a: $(LIB_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<

# test_bvh runs `choreo import` itself: the binary beside it.
$(BUILD)/tests/test_bvh: | $(BUILD)/choreo

$(BUILD)/tests/test_mean: $(BUILD)/tests/unit/test_mean.o $(BUILD)/tools/mean/mean.o \
		$(BUILD)/tests/unit/filter.o
	$(CC) $(CFLAGS) $(LDFLAGS) -Wl,--wrap=_cmocka_run_group_tests -o $@ $^ -lcmocka

# The unit tests link their own arena.c, built with the failing-allocator hook
# (CHOREO_TEST_HOOKS), ahead of the library: choreo itself has no hook.
$(BUILD)/tests/unit/%.o: CPPFLAGS += -DCHOREO_TEST_HOOKS
$(BUILD)/tests/arena_hook.o: generator/base/arena.c
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -DCHOREO_TEST_HOOKS $(CFLAGS) -c -o $@ $<

# Every unit test runs through tests/unit/filter.c's CHOREO_TEST filter.
$(BUILD)/tests/test_%: $(BUILD)/tests/unit/test_%.o $(BUILD)/tests/arena_hook.o \
		$(BUILD)/tests/unit/filter.o $(BUILD)/libchoreo.a
	$(CC) $(CFLAGS) $(LDFLAGS) -Wl,--wrap=_cmocka_run_group_tests -o $@ $^ -lcmocka $(LDLIBS)

# Installs the packages the build and the tests need, when they are missing.
deps:
	@tests/deps.sh

# One case at a time: T=PATTERN (a glob of case names: a unit test's function,
# a golden file, a bad input's NAME) runs only the cases it matches, in every
# suite (tests/README.md).
ifdef T
export CHOREO_TEST := $(T)
endif

# The edit-compile-test loop: unit, golden and bad input, side by side (under
# a minute on 2 cores). `make test` runs these and every slower suite.
check:
	@$(MAKE) --no-print-directory -j3 check-unit check-golden check-bad check-format \
		check-layering
check-unit: $(UNIT_BIN)
	@tests/run_unit.sh $(UNIT_BIN)
check-golden: all
	@tests/golden.sh $(BUILD)/choreo
check-bad: all
	@tests/bad.sh $(BUILD)/choreo
check-layering:
	@tests/layering.sh

# The C style is .clang-format's: `make format` rewrites the sources to it,
# `make check` fails on a file that differs.
FORMAT_SRC := $(sort $(wildcard generator/*.[ch] generator/*/*.[ch] tests/unit/*.[ch] \
	tests/fuzz/*.c tests/bench/*.c tools/mean/*.[ch]))
format:
	@clang-format -i $(FORMAT_SRC)
check-format:
	@mkdir -p $(BUILD)
	@if clang-format --dry-run -Werror $(FORMAT_SRC) 2>$(BUILD)/format.log; then \
		echo "format: $(words $(FORMAT_SRC)) passed, 0 failed"; \
	else sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: .*/\1/p' $(BUILD)/format.log | sort -u | \
		sed 's/^/format: FAIL /'; echo "format: run make format"; exit 1; fi

test: deps all $(UNIT_BIN)
	@$(MAKE) --no-print-directory check-format
	@tests/layering.sh
	@tests/run_unit.sh $(UNIT_BIN)
	@tests/golden.sh $(BUILD)/choreo
	@tests/slide.sh $(BUILD)/choreo
	@tests/walk_legs.sh $(BUILD)/choreo
	@tests/bad.sh $(BUILD)/choreo
	@tests/import.sh $(BUILD)/choreo
	@tests/diff.sh $(BUILD)/choreo
	@tests/completion.sh $(BUILD)/choreo
	@tests/man.sh $(BUILD)/choreo
	@tests/povray.sh $(BUILD)/choreo
	@tests/faults.sh $(BUILD)/choreo
	@tests/hostile.sh $(BUILD)/choreo
	@tests/signals.sh $(BUILD)/choreo
	@tests/determinism.sh $(BUILD)/choreo
	@tests/render.sh $(BUILD)/choreo
	@tests/slurm.sh $(BUILD)/choreo
	@tests/blur.sh $(BUILD)/choreo

# No leak and no memory error on the examples and on bad input.
valgrind: deps all
	@tests/valgrind.sh $(BUILD)/choreo

golden: all
	@tests/golden.sh --update $(BUILD)/choreo

demo: deps all
	@tests/demo.sh $(BUILD)/choreo
	@tests/demo.sh $(BUILD)/choreo choreos/bench.yaml

# The demo's walkers in motion: frames 36 to 47 of the demo with 8 samples a
# frame over a half-open shutter (choreo --motion-blur), into out/walk_blur,
# with a contact sheet.
demo-blur: deps all
	@tools/choreo-render --choreo $(BUILD)/choreo --motion-blur 8,0.5 -f 36-47 \
		-o out/walk_blur --sheet choreos/walk.yaml

mocap: deps all
	@tests/mocap.sh $(BUILD)/choreo

# Every frame of CHOREOGRAPHY (default the demo) to PNG; RENDER_OPTS=... adds
# choreo-render options (-f 0-95/4, -s 320x240, --hosts farm.txt ...).
CHOREOGRAPHY ?= choreos/walk.yaml
render: deps all
	@tools/choreo-render --choreo $(BUILD)/choreo $(RENDER_OPTS) $(CHOREOGRAPHY)

# The six ordinal views as stick figures of CHOREOGRAPHY, on a contact sheet.
check-render: deps all
	@CHECK_OPTS='$(CHECK_OPTS)' tests/check_render.sh $(BUILD)/choreo $(CHOREOGRAPHY)

# Built apart with the release flags (no -g), so that the measured binary is
# the one users install.
bench: deps
	@$(MAKE) --no-print-directory BUILD=build/release OPT=-O2 all
	@tests/bench/bench.sh build/release/choreo

asan:
	CHOREO_SHAPES=$(CURDIR)/shapes CHOREO_NUMFMT_MILLIONS=1 $(MAKE) BUILD=build/asan OPT='-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all' \
		LDFLAGS='-fsanitize=address,undefined' test

install: all
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(SHAPES_DIR) $(DESTDIR)$(PREFIX)/lib/choreo
	install -m 755 $(BUILD)/choreo $(DESTDIR)$(PREFIX)/bin/choreo
	install -m 755 tools/choreo-render $(DESTDIR)$(PREFIX)/bin/choreo-render
	install -m 755 tools/choreo-render-job $(DESTDIR)$(PREFIX)/lib/choreo/choreo-render-job
	install -m 755 $(BUILD)/choreo-mean $(DESTDIR)$(PREFIX)/lib/choreo/choreo-mean
	install -m 644 tools/choreo-render-png.sh $(DESTDIR)$(PREFIX)/lib/choreo/choreo-render-png.sh
	install -m 644 tools/choreo-render-backend-slurm.sh $(DESTDIR)$(PREFIX)/lib/choreo/choreo-render-backend-slurm.sh
	install -m 644 shapes/*.inc $(DESTDIR)$(SHAPES_DIR)
	install -d $(DESTDIR)$(MAN_DIR)/man1 $(DESTDIR)$(MAN_DIR)/man5 $(DESTDIR)$(COMPLETION_DIR)
	install -m 644 docs/man/choreo.1 docs/man/choreo-render.1 $(DESTDIR)$(MAN_DIR)/man1
	install -m 644 docs/man/choreo.5 docs/man/choreo-stage.5 $(DESTDIR)$(MAN_DIR)/man5
	install -m 644 tools/completion/choreo $(DESTDIR)$(COMPLETION_DIR)/choreo
	install -m 644 tools/completion/choreo $(DESTDIR)$(COMPLETION_DIR)/choreo-render

clean:
	rm -rf build

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)

# libFuzzer over the loader and the scene writer (clang), seeded with every
# example and every bad input; crashers land in build/fuzz/ to become cases.
FUZZ_SECONDS ?= 300
FUZZ_FLAGS := -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
fuzz: deps
	@mkdir -p build/fuzz/corpus tests/fuzz/work
	@ln -sfn ../../../choreos/library tests/fuzz/work/library
	clang -std=c11 -D_POSIX_C_SOURCE=200809L -ffp-contract=off $(FUZZ_FLAGS) \
		-o build/fuzz/fuzz_load tests/fuzz/fuzz_load.c $(LIB_SRC) -lyaml -lm
	cp choreos/*.yaml build/fuzz/corpus/
	-cp tests/bad/*.yaml build/fuzz/corpus/ 2>/dev/null
	build/fuzz/fuzz_load -dict=tests/fuzz/choreo.dict -max_total_time=$(FUZZ_SECONDS) -max_len=65536 -timeout=5 \
		-rss_limit_mb=2048 -artifact_prefix=build/fuzz/ build/fuzz/corpus tests/fuzz/regressions
	@mkdir -p build/fuzz/bvh_corpus
	clang -std=c11 -D_POSIX_C_SOURCE=200809L -ffp-contract=off $(FUZZ_FLAGS) \
		-o build/fuzz/fuzz_bvh tests/fuzz/fuzz_bvh.c $(LIB_SRC) -lyaml -lm
	cp tests/bad/*.bvh tests/unit/fixtures/bvh/*.bvh build/fuzz/bvh_corpus/
	head -c 60000 choreos/mocap/131_01.bvh >build/fuzz/bvh_corpus/131_01_head.bvh
	build/fuzz/fuzz_bvh -max_total_time=$(FUZZ_SECONDS) -max_len=65536 -timeout=5 \
		-rss_limit_mb=2048 -artifact_prefix=build/fuzz/bvh- build/fuzz/bvh_corpus
	@mkdir -p build/fuzz/pov_corpus
	clang -std=c11 -D_POSIX_C_SOURCE=200809L -ffp-contract=off $(FUZZ_FLAGS) \
		-o build/fuzz/fuzz_povread tests/fuzz/fuzz_povread.c $(LIB_SRC) -lyaml -lm
	cp golden/*.pov build/fuzz/pov_corpus/
	build/fuzz/fuzz_povread -max_total_time=$(FUZZ_SECONDS) -max_len=65536 -timeout=5 \
		-dict=tests/fuzz/povread.dict -rss_limit_mb=2048 -artifact_prefix=build/fuzz/pov- build/fuzz/pov_corpus
