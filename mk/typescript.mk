# TypeScript: the generated ES module package (generated/typescript) and its conformance driver
# (conformance/drivers/typescript). Everything npm installs or builds goes to build/typescript/:
#   build/typescript/            the pinned tools (package.json and package-lock.json of
#                                conformance/drivers/typescript, `npm ci`), eslint.config.mjs
#   build/typescript/xfgcu/      a copy of generated/typescript, compiled into dist/
#   build/typescript/driver/     the driver and the node:test tests, compiled into dist/
# node_modules/xfgcu is a link to the compiled package, so the driver imports it by name.
TS_DIR := build/typescript
TS_TOOLS := conformance/drivers/typescript
TS_STAMP := $(TS_DIR)/node_modules/.xfgcu-tools
TSC := $(TS_DIR)/node_modules/.bin/tsc
ESLINT := $(TS_DIR)/node_modules/.bin/eslint
TS_SOURCES := $(shell find generated/typescript generated/web $(TS_TOOLS) -type f -not -path '*/node_modules/*' 2>/dev/null)

DRIVERS += typescript-driver
LANG_TESTS += typescript-test

.PHONY: typescript-tools typescript-driver typescript-test typescript-lint typescript-unit typescript-pack

$(TS_STAMP): $(TS_TOOLS)/package.json $(TS_TOOLS)/package-lock.json
	mkdir -p $(TS_DIR)
	cp $(TS_TOOLS)/package.json $(TS_TOOLS)/package-lock.json $(TS_DIR)/
	cd $(TS_DIR) && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error
	touch $@

typescript-tools: $(TS_STAMP)

$(TS_DIR)/.built: $(TS_STAMP) $(TS_SOURCES)
	rm -rf $(TS_DIR)/xfgcu $(TS_DIR)/driver
	cp -r generated/typescript $(TS_DIR)/xfgcu
	$(TSC) -p $(TS_DIR)/xfgcu
	ln -sfn ../xfgcu $(TS_DIR)/node_modules/xfgcu
	mkdir -p $(TS_DIR)/driver
	cp -r $(TS_TOOLS)/driver.ts $(TS_TOOLS)/test $(TS_TOOLS)/tsconfig.json $(TS_DIR)/driver/
	cp $(TS_TOOLS)/eslint.config.mjs $(TS_DIR)/
	$(TSC) -p $(TS_DIR)/driver
	touch $@

## typescript-driver: compile the package and the TypeScript conformance driver (conformance/driver typescript)
typescript-driver: $(TS_DIR)/.built

## typescript-test: tsc (strict, in the build), eslint, node --test, and npm pack installed into a fresh project
typescript-test: typescript-lint typescript-unit typescript-pack

# The strict type check is the build's: $(TS_DIR)/.built runs tsc -p on the package and on the
# driver with their strict tsconfig, and tsc exits non-zero on any type error. ESLint runs again
# only when what it reads changed (the sources, the page, its configuration and the pinned tools).
typescript-lint: $(TS_DIR)/.linted

$(TS_DIR)/.linted: $(TS_DIR)/.built
	rm -rf $(TS_DIR)/web && cp -r generated/web $(TS_DIR)/web
	cd $(TS_DIR) && node_modules/.bin/eslint --max-warnings 0 xfgcu/src driver/driver.ts driver/test web
	touch $@

typescript-unit: $(TS_DIR)/.built
	node --test $(TS_DIR)/driver/dist/test/

# The package as users get it: `npm pack`, installed into an empty project that imports it.
typescript-pack: $(TS_DIR)/.built
	rm -rf $(TS_DIR)/pack && mkdir -p $(TS_DIR)/pack/consumer
	cd $(TS_DIR)/xfgcu && npm pack --silent --pack-destination ../pack > ../pack/name
	cd $(TS_DIR)/pack/consumer && echo '{"name":"consumer","private":true,"type":"module"}' > package.json \
	  && npm install --silent --offline --no-audit --no-fund ../$$(cat ../name)
	cp $(TS_TOOLS)/consumer.mjs $(TS_DIR)/pack/consumer/
	cd $(TS_DIR)/pack/consumer && node consumer.mjs $$(cat ../name)

## bench-typescript: xfgcu against the hand-written DataView codec of bench/typescript (make bench); the last stdout line is JSON
.PHONY: bench-typescript
bench-typescript: $(TS_DIR)/.built
	node bench/typescript/bench.mjs
