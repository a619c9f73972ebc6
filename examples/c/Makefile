# Builds the C examples against the drins C API.
#   make                    # links libdrins.so from ../../target/release (rpath set)
#   make static             # links libdrins.a instead
#   make PROFILE=debug      # use target/debug
# First build the library: cargo build -p drins-capi --release
PROFILE ?= release
LIBDIR  ?= ../../target/$(PROFILE)
INCDIR  ?= ../../capi/include
CC      ?= gcc
CFLAGS  ?= -std=c99 -Wall -Wextra -Werror -pedantic -O2 -g
EXAMPLES = stationary_tpr csv_truth covariance

all: $(EXAMPLES)
static: $(EXAMPLES:%=%_static)

%: %.c $(INCDIR)/drins.h
	$(CC) $(CFLAGS) -I$(INCDIR) $< -o $@ -L$(LIBDIR) -ldrins -Wl,-rpath,$(abspath $(LIBDIR))

%_static: %.c $(INCDIR)/drins.h
	$(CC) $(CFLAGS) -I$(INCDIR) $< -o $@ $(LIBDIR)/libdrins.a -lpthread -ldl -lm

truth.csv: gen_truth_csv.py
	python3 gen_truth_csv.py > $@

run: all
	./stationary_tpr stationary_tpr.json 3
	./csv_truth truth.csv csv_truth.json
	./covariance stationary_tpr.json conventional,tpr

clean:
	rm -f $(EXAMPLES) $(EXAMPLES:%=%_static)

.PHONY: all static run clean
