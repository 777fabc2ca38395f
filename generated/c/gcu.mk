# Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
#
# A Makefile fragment for firmware builds that do not use CMake:
#   include path/to/generated/c/gcu.mk
#   CFLAGS += $(GCU_CFLAGS)
#   SRCS   += $(GCU_SRCS)              # gcu.c and its hand-written parts: the codec
#   # SRCS += $(GCU_REFLECT_SRCS)      # gcu_reflect.c, gcu_reflect_find.c: optional field tables
#   # CFLAGS += $(GCU_NEWEST_ONLY)     # leave out the older protocol versions (smaller)
# GCU_DIR is where this file is, unless you set it before including it.
ifndef GCU_DIR
GCU_DIR := $(patsubst %/,%,$(dir $(lastword $(MAKEFILE_LIST))))
endif
# The codec's own version, and the document revision it implements. (Not GCU_VERSION: that is
# gcu.h's macro for the protocol version byte.)
GCU_CODEC_VERSION := 0.4.0
GCU_DOCUMENT_REVISION := 2.0.6
GCU_SRCS := $(GCU_DIR)/gcu.c $(GCU_DIR)/gcu_status.c $(GCU_DIR)/gcu_stream.c $(GCU_DIR)/gcu_time.c
# gcu.h is the API; gcu_internal.h is shared by the codec's files only.
GCU_HDRS := $(GCU_DIR)/gcu.h $(GCU_DIR)/gcu_internal.h
GCU_REFLECT_SRCS := $(GCU_DIR)/gcu_reflect.c $(GCU_DIR)/gcu_reflect_find.c
GCU_REFLECT_HDRS := $(GCU_DIR)/gcu_reflect.h
GCU_CFLAGS := -I$(GCU_DIR)
# Every older protocol version left out: only V0.2 (version byte 2) is built.
GCU_NEWEST_ONLY := -DGCU_NO_V0_1
