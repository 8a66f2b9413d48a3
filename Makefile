# Thin wrapper: the build is CMake's. `make demo` and `make test` work on a fresh Debian 12.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

# Every Debian package the build, the tests and the demo need.
APT_PACKAGES := cmake g++ make pkg-config \
    libembree-dev libassimp-dev libopenimageio-dev libopenexr-dev libeigen3-dev \
    nlohmann-json3-dev libtinygltf-dev libgtest-dev libtbb-dev libcli11-dev libqhull-dev \
    libbullet-dev libnanoflann-dev libcpp-httplib-dev libarchive-dev libdeflate-dev \
    assimp-testmodels fonts-dejavu-core chromium nodejs python3 slurm-wlm munge

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: deps build demo test clean

deps:
	@missing=""; \
	for p in $(APT_PACKAGES) $(EXTRA_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'install ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "deps: installing$$missing"; \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get update -qq && \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing; \
	else echo "deps: all $(words $(APT_PACKAGES) $(EXTRA_PACKAGES)) packages present"; fi

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j$(JOBS)

demo: build
	./examples/demo.sh $(BUILD)/ov9d

# The browser tests' node packages (playwright-core, in node_modules/), as package-lock.json
# pins them; it drives Debian's chromium and must never download a browser of its own.
node_modules/.package-lock.json: package.json package-lock.json | deps
	PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund

test: build node_modules/.package-lock.json
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

clean:
	rm -rf $(BUILD)
