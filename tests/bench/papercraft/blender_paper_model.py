# SPDX-License-Identifier: GPL-2.0-or-later
# Runs inside Blender (3.4, headless): for each OBJ (mm), import it, then time the Export Paper Model
# add-on's unfold + SVG export (bpy.ops.export_mesh.paper_model, A4, 10 mm margin, 5 mm tabs, no
# texture, true size: automatic scaling off, islands limited to the printable area) and count its
# islands. One line per file on stdout:
#   blender_paper_model file=NAME faces=F seconds=S cpu_s=C islands=N pages=P status=ok|failed error="..."
# Usage: blender -b --factory-startup --python-exit-code 1 --python blender_paper_model.py -- OUT_DIR OBJ...
import glob
import os
import sys
import time

import addon_utils
import bpy
import mathutils


def args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) < 2:
        raise SystemExit("usage: blender ... --python blender_paper_model.py -- OUT_DIR OBJ...")
    return argv[0], argv[1:]


def clear_scene():
    if bpy.context.object and bpy.context.object.mode != 'OBJECT':
        bpy.ops.object.mode_set(mode='OBJECT')
    for ob in list(bpy.data.objects):
        bpy.data.objects.remove(ob, do_unlink=True)
    for me in list(bpy.data.meshes):
        bpy.data.meshes.remove(me)


def import_obj(path):
    # The OBJ is in mm; Blender's unit is the metre, so scale by 1/1000 and keep the axes.
    bpy.ops.wm.obj_import(filepath=path, global_scale=0.001, forward_axis='Y', up_axis='Z')
    ob = bpy.context.selected_objects[0]
    bpy.context.view_layer.objects.active = ob
    return ob


def island_count(mod, ob):
    # The add-on's own unfolder, as its operator prepares it (islands before page fitting).
    bpy.ops.object.mode_set(mode='EDIT')
    try:
        unfolder = mod.Unfolder(ob)
        settings = bpy.context.scene.paper_model
        cage = mathutils.Vector((settings.output_size_x, settings.output_size_y))
        unfolder.prepare(cage, scale=bpy.context.scene.unit_settings.scale_length, limit_by_page=settings.limit_by_page)
        return len(unfolder.mesh.islands)
    finally:
        bpy.ops.object.mode_set(mode='OBJECT')


def main():
    out_dir, objs = args()
    mod = addon_utils.enable("io_export_paper_model", default_set=True)
    if mod is None:
        raise SystemExit("the add-on io_export_paper_model could not be enabled")
    settings = bpy.context.scene.paper_model
    settings.use_auto_scale = False  # true size, as bench_unfold: 1 mm of mesh is 1 mm of paper
    settings.scale = 1
    settings.limit_by_page = True  # the add-on's own way to keep islands within a page
    settings.output_size_x, settings.output_size_y = 0.190, 0.277  # A4 less 10 mm margins
    for path in objs:
        clear_scene()
        ob = import_obj(path)
        name = os.path.splitext(os.path.basename(path))[0]
        svg = os.path.join(out_dir, name + ".svg")
        faces = len(ob.data.polygons)
        status, error = "ok", ""
        t0, c0 = time.perf_counter(), time.process_time()
        try:
            bpy.ops.export_mesh.paper_model(
                filepath=svg, file_format='SVG', page_size_preset='A4', output_margin=0.010,
                sticker_width=0.005, output_type='NONE', scale=1, do_create_stickers=True, do_create_numbers=True)
        except RuntimeError as e:  # the operator's ERROR report, e.g. "An island is too big to fit onto page"
            status, error = "failed", str(e).strip().replace('"', "'").replace("\n", " ")
        seconds, cpu = time.perf_counter() - t0, time.process_time() - c0
        try:
            islands = island_count(mod, ob)
        except Exception as e:  # noqa: BLE001 - reported, not fatal
            islands, error = -1, error + " (island count: {})".format(e)
        pages = len(glob.glob(os.path.join(out_dir, name + "*.svg")))
        print('blender_paper_model file={} faces={} seconds={:.3f} cpu_s={:.3f} islands={} pages={} status={} error="{}"'.format(
            name, faces, seconds, cpu, islands, pages if status == "ok" else 0, status, error), flush=True)


main()
