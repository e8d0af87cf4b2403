# The VTK peers (issue 14, peers/vtk/README.md): VTK 9.1's Bunyk ray caster and ZSweep mapper
# beside our renderers. umvr-vtk-peer is built with `make build` when CMake finds VTK.
#   make peer-table                the peer table (results/peers.md) for Blunt, SPX, Post at 512^2-2048^2
#   make peer-table PEER_SIZES=512 one size only
#   make peer-table-only           results/peers.md again from results/peers.json, measuring nothing
#   make peers-authors VFRAY_SRC=DIR ZSWEEP_SRC=DIR   the authors' own VF-Ray and ZSweep timed beside ours (peers/authors/README.md)
# A rerun takes the rows already in results/peers.json (PEER_FORCE=1 measures them again).
# Variables: PEER_DATASETS="blunt spx post", PEER_ALGORITHMS="vfray bunyk zsweep" (ours, measured
# in the same run), PEER_REPEAT=1 (frames after the first; VTK's ZSweep takes minutes for one),
# PEER_TIMEOUT=1800 (seconds for one run), PEER_NOTE="..." (a line for the table's header), NO_DATA=1.
PEER_SIZES      ?= 512 1024 2048
PEER_DATASETS   ?= blunt spx post
PEER_ALGORITHMS ?= vfray bunyk zsweep
PEER_REPEAT     ?= 1
PEER_TIMEOUT    ?= 1800

.PHONY: peer-table peer-table-only

peer-table: build accuracy-data
	@test -x $(BUILD)/bin/umvr-vtk-peer || { echo "peer-table: $(BUILD)/bin/umvr-vtk-peer is not built (needs libvtk9-dev: make deps, then make build)"; exit 1; }
	$(ACC_UMVR) $(PY) harness/tables/peer_table.py --sizes $(PEER_SIZES) --datasets $(PEER_DATASETS) \
	  --algorithms $(PEER_ALGORITHMS) --repeat $(PEER_REPEAT) --timeout $(PEER_TIMEOUT) \
	  $(if $(PEER_FORCE),--force) $(if $(PEER_NOTE),--note "$(PEER_NOTE)")
	$(PY) plots/plot_peer_gallery.py

peer-table-only:
	$(PY) harness/tables/peer_table.py --table-only

# The authors' own codes (peers/authors/README.md): VF-Ray (idvr/vfray) and ZSweep
# (ctsilva/demo-zsweep), from checkouts given as VFRAY_SRC and ZSWEEP_SRC, patched and built in
# build-peers-authors/, timed side by side with ours (results in build-peers-authors/out/).
.PHONY: peers-authors
peers-authors: build datasets
	@test -n "$(VFRAY_SRC)" -a -n "$(ZSWEEP_SRC)" || { echo "peers-authors: set VFRAY_SRC and ZSWEEP_SRC to checkouts of github.com/idvr/vfray and github.com/ctsilva/demo-zsweep"; exit 2; }
	VFRAY_SRC=$(abspath $(VFRAY_SRC)) ZSWEEP_SRC=$(abspath $(ZSWEEP_SRC)) UMVR=$(abspath $(UMVR)) peers/authors/measure.sh
