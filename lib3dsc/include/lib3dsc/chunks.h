/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * lib3dsc chunk list: the one table every part of the library reads.
 *
 * LIB3DSC_CHUNK_LIST(X) calls X(NAME, ID, LAYOUT, PARENTS) once per known chunk:
 *   NAME     the conventional upper-case name (as in 3D Studio's own headers)
 *   ID       the 16-bit chunk id
 *   LAYOUT   a lib3dsc_layout suffix: how the payload is laid out
 *   PARENTS  a lib3dsc_parents suffix: where the chunk may stand
 * The enum below, the reader's decoder, lib3dsc_chunk_name() and `3dsc dump`
 * are all generated from it, so a chunk is defined here once.
 */
#ifndef LIB3DSC_CHUNKS_H
#define LIB3DSC_CHUNKS_H

/* Where a chunk may stand: the placement check of the reader (a known
 * chunk outside its set is reported and kept as unknown) and of
 * lib3dsc_chunk_allowed_in().  Colour and percent chunks are "global" and so
 * have wide sets; the rest follow 3dsinfo.txt, widened where real files (see
 * data/) put a chunk elsewhere.
 *
 * LIB3DSC_PARENT_SET_LIST(X) calls X(SET, RULE) once per set, in the order
 * of the lib3dsc_parents values:
 *   RULE  TOP     no parent: the first chunk of a file only
 *         ANY     below any chunk, known or not
 *         LISTED  below the chunks LIB3DSC_PARENT_LIST names for SET
 *         LISTED_MAPS  those, and every block of LIB3DSC_MAP_LIST
 * LIB3DSC_PARENT_LIST(X) calls X(SET, PARENT) once per chunk a LISTED or
 * LISTED_MAPS set allows as the parent, PARENT a LIB3DSC_CHUNK_LIST name. */
#define LIB3DSC_PARENT_SET_LIST(X) \
    X(ROOT,       TOP) \
    X(ANY,        ANY) \
    X(PRJ,        LISTED) \
    X(SCALE,      LISTED) \
    X(SHAPER,     LISTED) \
    X(LOFTER,     LISTED) \
    X(MAIN,       LISTED) \
    X(MAIN_PRJ,   LISTED) \
    X(MDATA,      LISTED) \
    X(MDATA_MLIB, LISTED) \
    X(COLOR,      LISTED)      /* chunks that hold a colour */ \
    X(PERCENT,    LISTED_MAPS) /* chunks that hold a percentage, and maps */ \
    X(FOG,        LISTED) \
    X(DCUE,       LISTED) \
    X(DEFVIEW,    LISTED) \
    X(OBJECT,     LISTED) \
    X(OBJ_MESH,   LISTED) \
    X(MESH,       LISTED) \
    X(FACES,      LISTED) \
    X(FACES_MESH, LISTED) \
    X(LIGHT,      LISTED) \
    X(LIGHT_SPOT, LISTED) \
    X(CAMERA,     LISTED) \
    X(VIEWPORT,   LISTED) \
    X(LAYOUT,     LISTED) \
    X(MATLIB,     LISTED)      /* material blocks */ \
    X(MAT,        LISTED) \
    X(MAT_BUMP,   LISTED) \
    X(MAT_MAP,    LISTED_MAPS) \
    X(MAP,        LISTED_MAPS) /* the eight maps and eight masks only */ \
    X(KF,         LISTED) \
    X(NODE,       LISTED)

#define LIB3DSC_PARENT_LIST(X) \
    X(PRJ,        CMAGIC) \
    X(SCALE,      MDATA) \
    X(SCALE,      SMAGIC) \
    X(SCALE,      LMAGIC) \
    X(SHAPER,     SMAGIC) \
    X(LOFTER,     LMAGIC) \
    X(MAIN,       M3DMAGIC) \
    X(MAIN_PRJ,   M3DMAGIC) \
    X(MAIN_PRJ,   CMAGIC) \
    X(MDATA,      MDATA) \
    X(MDATA_MLIB, MDATA) \
    X(MDATA_MLIB, MLIBMAGIC) \
    X(COLOR,      SOLID_BGND) \
    X(COLOR,      V_GRADIENT) \
    X(COLOR,      AMBIENT_LIGHT) \
    X(COLOR,      FOG) \
    X(COLOR,      LAYER_FOG) \
    X(COLOR,      N_DIRECT_LIGHT) \
    X(COLOR,      MAT_AMBIENT) \
    X(COLOR,      MAT_DIFFUSE) \
    X(COLOR,      MAT_SPECULAR) \
    X(PERCENT,    MAT_SHININESS) \
    X(PERCENT,    MAT_SHIN2PCT) \
    X(PERCENT,    MAT_SHIN3PCT) \
    X(PERCENT,    MAT_TRANSPARENCY) \
    X(PERCENT,    MAT_XPFALL) \
    X(PERCENT,    MAT_REFBLUR) \
    X(PERCENT,    MAT_SELF_ILPCT) \
    X(FOG,        FOG) \
    X(FOG,        LAYER_FOG) \
    X(DCUE,       DISTANCE_CUE) \
    X(DEFVIEW,    DEFAULT_VIEW) \
    X(OBJECT,     NAMED_OBJECT) \
    X(OBJ_MESH,   NAMED_OBJECT) \
    X(OBJ_MESH,   N_TRI_OBJECT) \
    X(MESH,       N_TRI_OBJECT) \
    X(FACES,      FACE_ARRAY) \
    X(FACES_MESH, FACE_ARRAY) \
    X(FACES_MESH, N_TRI_OBJECT) \
    X(LIGHT,      N_DIRECT_LIGHT) \
    X(LIGHT_SPOT, N_DIRECT_LIGHT) \
    X(LIGHT_SPOT, DL_SPOTLIGHT) \
    X(CAMERA,     N_CAMERA) \
    X(VIEWPORT,   MDATA) \
    X(VIEWPORT,   KFDATA) \
    X(VIEWPORT,   SMAGIC) \
    X(VIEWPORT,   LMAGIC) \
    X(LAYOUT,     VIEWPORT_LAYOUT) \
    X(MATLIB,     MDATA) \
    X(MATLIB,     MLIBMAGIC) \
    X(MATLIB,     MATMAGIC) \
    X(MAT,        MAT_ENTRY) \
    X(MAT_BUMP,   MAT_ENTRY) \
    X(MAT_BUMP,   MAT_BUMPMAP) \
    X(MAT_MAP,    MAT_ENTRY) \
    X(KF,         KFDATA) \
    X(NODE,       AMBIENT_NODE_TAG) \
    X(NODE,       OBJECT_NODE_TAG) \
    X(NODE,       CAMERA_NODE_TAG) \
    X(NODE,       TARGET_NODE_TAG) \
    X(NODE,       LIGHT_NODE_TAG) \
    X(NODE,       L_TARGET_NODE_TAG) \
    X(NODE,       SPOTLIGHT_NODE_TAG)

/* LIB3DSC_PARENTS_ROOT = 0, LIB3DSC_PARENTS_ANY, ... */
typedef enum lib3dsc_parents {
#define LIB3DSC_X_PARENTS_ENUM_(set, rule) LIB3DSC_PARENTS_##set,
    LIB3DSC_PARENT_SET_LIST(LIB3DSC_X_PARENTS_ENUM_)
#undef LIB3DSC_X_PARENTS_ENUM_
    LIB3DSC_PARENTS_COUNT_
} lib3dsc_parents;

/* Payload layouts.  Values are little-endian; "w" word (u16), "d" dword
 * (u32), "f" float, "z" NUL-terminated string.  Chunks marked "+ sub" have
 * sub-chunks after the fields.  The decoded record is the lib3dsc_value
 * member named in brackets. */
typedef enum lib3dsc_layout {
    LIB3DSC_LAYOUT_CONTAINER = 0, /* sub-chunks only                     */
    LIB3DSC_LAYOUT_FLAG,          /* nothing: presence is the value      */
    LIB3DSC_LAYOUT_OPAQUE,        /* known id, bytes delivered raw        */
    LIB3DSC_LAYOUT_U8,            /* b                        [u8]       */
    LIB3DSC_LAYOUT_U16,           /* w                        [u16]      */
    LIB3DSC_LAYOUT_U32,           /* d                        [u32]      */
    LIB3DSC_LAYOUT_FLOAT,         /* f                        [f32]      */
    LIB3DSC_LAYOUT_DOUBLE,        /* 8-byte IEEE double       [f64]      */
    LIB3DSC_LAYOUT_STRZ,          /* z                        [str]      */
    LIB3DSC_LAYOUT_NAMED,         /* z + sub                  [str]      */
    LIB3DSC_LAYOUT_COLOR_F,       /* f f f                    [color_f]  */
    LIB3DSC_LAYOUT_COLOR_24,      /* b b b                    [color_24] */
    LIB3DSC_LAYOUT_VECTOR,        /* f f f                    [vec]      */
    LIB3DSC_LAYOUT_RANGE,         /* f f                      [range]    */
    LIB3DSC_LAYOUT_BOX,           /* f*6: min xyz, max xyz    [box]      */
    LIB3DSC_LAYOUT_MATRIX,        /* f*12: 3 axes, origin     [matrix]   */
    LIB3DSC_LAYOUT_GRADIENT,      /* f + sub                  [gradient] */
    LIB3DSC_LAYOUT_FOG,           /* f f f f + sub            [fog]      */
    LIB3DSC_LAYOUT_DCUE,          /* f f f f + sub            [dcue]     */
    LIB3DSC_LAYOUT_LAYER_FOG,     /* f f f d + sub            [layer_fog]*/
    LIB3DSC_LAYOUT_LIGHT,         /* f*3 + sub                [light]    */
    LIB3DSC_LAYOUT_SPOTLIGHT,     /* f*5 + sub                [spot]     */
    LIB3DSC_LAYOUT_CAMERA,        /* f*8 + sub                [camera]   */
    LIB3DSC_LAYOUT_LOCAL_SHADOW,  /* f f w                    [shadow]   */
    LIB3DSC_LAYOUT_VIEW_LAYOUT,   /* w*7 + sub                [view_layout] */
    LIB3DSC_LAYOUT_VIEW_SIZE,     /* w*4                      [view_size] */
    LIB3DSC_LAYOUT_VIEW_DATA,     /* w*7 f*6 char[11]         [view_data] */
    LIB3DSC_LAYOUT_VIEW_STD,      /* f*4                      [view_std] */
    LIB3DSC_LAYOUT_VIEW_USER,     /* f*7                      [view_user] */
    LIB3DSC_LAYOUT_TEXINFO,       /* w f*21                   [texinfo]  */
    LIB3DSC_LAYOUT_BOXMAP,        /* z*6                      [boxmap]   */
    LIB3DSC_LAYOUT_ACUBIC,        /* b b w d d                [acubic]   */
    LIB3DSC_LAYOUT_KFHDR,         /* w z d                    [kfhdr]    */
    LIB3DSC_LAYOUT_KFSEG,         /* d d                      [kfseg]    */
    LIB3DSC_LAYOUT_NODE_HDR,      /* z w w w                  [node_hdr] */
    LIB3DSC_LAYOUT_POINT_ARRAY,   /* w, then x y z per vertex [count]    */
    LIB3DSC_LAYOUT_POINT_FLAGS,   /* w, then w per vertex     [count]    */
    LIB3DSC_LAYOUT_FACE_ARRAY,    /* w, then a b c flags per face + sub [count] */
    LIB3DSC_LAYOUT_MAT_GROUP,     /* z w, then w per entry    [mat_group] */
    LIB3DSC_LAYOUT_TEX_VERTS,     /* w, then u v per vertex   [count]    */
    LIB3DSC_LAYOUT_SMOOTH_GROUP,  /* d per face, no count     [count]    */
    LIB3DSC_LAYOUT_TRACK,         /* w d d d, then keys       [track]    */
    LIB3DSC_LAYOUT_COUNT_
} lib3dsc_layout;

#define LIB3DSC_CHUNK_LIST(X) \
    /* roots */ \
    X(M3DMAGIC,             0x4D4D, CONTAINER,   ROOT) \
    X(CMAGIC,               0xC23D, CONTAINER,   ROOT) \
    X(MLIBMAGIC,            0x3DAA, CONTAINER,   ROOT) \
    X(M3D_VERSION,          0x0002, U32,         MAIN) \
    X(M3D_KFVERSION,        0x0005, OPAQUE,      MAIN) \
    X(NULL_CHUNK,           0x0000, OPAQUE,      ANY) \
    /* the 2D shaper, lofter and material sections of a .prj */ \
    X(SMAGIC,               0x2D2D, CONTAINER,   PRJ) \
    X(LMAGIC,               0x2D3D, CONTAINER,   PRJ) \
    X(MATMAGIC,             0x3DFF, CONTAINER,   PRJ) \
    X(POLY_2D,              0x5000, OPAQUE,      SHAPER) \
    X(SHAPE_OK,             0x5010, FLAG,        SHAPER) \
    X(SHAPE_NOT_OK,         0x5011, FLAG,        SHAPER) \
    X(SHAPE_HOOK,           0x5020, OPAQUE,      SHAPER) \
    X(PATH_3D,              0x6000, OPAQUE,      LOFTER) \
    X(PATH_MATRIX,          0x6005, OPAQUE,      LOFTER) \
    X(SHAPE_2D,             0x6010, OPAQUE,      LOFTER) \
    X(M_SCALE,              0x6020, OPAQUE,      LOFTER) \
    X(M_TWIST,              0x6030, OPAQUE,      LOFTER) \
    X(M_TEETER,             0x6040, OPAQUE,      LOFTER) \
    X(M_FIT,                0x6050, OPAQUE,      LOFTER) \
    X(M_BEVEL,              0x6060, OPAQUE,      LOFTER) \
    X(XZ_CURVE,             0x6070, OPAQUE,      LOFTER) \
    X(YZ_CURVE,             0x6080, OPAQUE,      LOFTER) \
    X(INTERPCT,             0x6090, U16,         LOFTER) \
    X(DEFORM_LIMIT,         0x60A0, OPAQUE,      LOFTER) \
    X(USE_CONTOUR,          0x6100, FLAG,        LOFTER) \
    X(USE_TWEEN,            0x6110, FLAG,        LOFTER) \
    X(USE_SCALE,            0x6120, FLAG,        LOFTER) \
    X(USE_TWIST,            0x6130, FLAG,        LOFTER) \
    X(USE_TEETER,           0x6140, FLAG,        LOFTER) \
    X(USE_FIT,              0x6150, FLAG,        LOFTER) \
    X(USE_BEVEL,            0x6160, FLAG,        LOFTER) \
    /* global colour and percent chunks */ \
    X(COLOR_F,              0x0010, COLOR_F,     COLOR) \
    X(COLOR_24,             0x0011, COLOR_24,    COLOR) \
    X(LIN_COLOR_24,         0x0012, COLOR_24,    COLOR) \
    X(LIN_COLOR_F,          0x0013, COLOR_F,     COLOR) \
    X(INT_PERCENTAGE,       0x0030, U16,         PERCENT) \
    X(FLOAT_PERCENTAGE,     0x0031, FLOAT,       PERCENT) \
    X(DOUBLE_PERCENTAGE,    0x0032, DOUBLE,      PERCENT) \
    /* editor */ \
    X(MDATA,                0x3D3D, CONTAINER,   MAIN_PRJ) \
    X(MESH_VERSION,         0x3D3E, U32,         MDATA_MLIB) \
    X(MASTER_SCALE,         0x0100, FLOAT,       SCALE) \
    X(BIT_MAP,              0x1100, STRZ,        MDATA) \
    X(USE_BIT_MAP,          0x1101, FLAG,        MDATA) \
    X(SOLID_BGND,           0x1200, CONTAINER,   MDATA) \
    X(USE_SOLID_BGND,       0x1201, FLAG,        MDATA) \
    X(V_GRADIENT,           0x1300, GRADIENT,    MDATA) \
    X(USE_V_GRADIENT,       0x1301, FLAG,        MDATA) \
    X(LO_SHADOW_BIAS,       0x1400, FLOAT,       MDATA) \
    X(HI_SHADOW_BIAS,       0x1410, FLOAT,       MDATA) \
    X(SHADOW_MAP_SIZE,      0x1420, U16,         MDATA) \
    X(SHADOW_SAMPLES,       0x1430, U16,         MDATA) \
    X(SHADOW_RANGE,         0x1440, U32,         MDATA) \
    X(SHADOW_FILTER,        0x1450, FLOAT,       MDATA) \
    X(RAY_BIAS,             0x1460, FLOAT,       MDATA) \
    X(RAYSHADE,             0x1470, FLAG,        MDATA) \
    X(O_CONSTS,             0x1500, VECTOR,      MDATA) \
    X(AMBIENT_LIGHT,        0x2100, CONTAINER,   MDATA) \
    X(FOG,                  0x2200, FOG,         MDATA) \
    X(USE_FOG,              0x2201, FLAG,        MDATA) \
    X(FOG_BGND,             0x2210, FLAG,        FOG) \
    X(DISTANCE_CUE,         0x2300, DCUE,        MDATA) \
    X(USE_DISTANCE_CUE,     0x2301, FLAG,        MDATA) \
    X(LAYER_FOG,            0x2302, LAYER_FOG,   MDATA) \
    X(USE_LAYER_FOG,        0x2303, FLAG,        MDATA) \
    X(DCUE_BGND,            0x2310, FLAG,        DCUE) \
    X(DEFAULT_VIEW,         0x3000, CONTAINER,   MDATA) \
    X(VIEW_TOP,             0x3010, VIEW_STD,    DEFVIEW) \
    X(VIEW_BOTTOM,          0x3020, VIEW_STD,    DEFVIEW) \
    X(VIEW_LEFT,            0x3030, VIEW_STD,    DEFVIEW) \
    X(VIEW_RIGHT,           0x3040, VIEW_STD,    DEFVIEW) \
    X(VIEW_FRONT,           0x3050, VIEW_STD,    DEFVIEW) \
    X(VIEW_BACK,            0x3060, VIEW_STD,    DEFVIEW) \
    X(VIEW_USER,            0x3070, VIEW_USER,   DEFVIEW) \
    X(VIEW_CAMERA,          0x3080, STRZ,        DEFVIEW) \
    X(VIEW_WINDOW,          0x3090, OPAQUE,      DEFVIEW) \
    /* objects */ \
    X(NAMED_OBJECT,         0x4000, NAMED,       MDATA) \
    X(OBJ_HIDDEN,           0x4010, FLAG,        OBJECT) \
    X(OBJ_VIS_LOFTER,       0x4011, FLAG,        OBJECT) \
    X(OBJ_DOESNT_CAST,      0x4012, FLAG,        OBJECT) \
    X(OBJ_MATTE,            0x4013, FLAG,        OBJECT) \
    X(OBJ_FAST,             0x4014, FLAG,        OBJECT) \
    X(OBJ_PROCEDURAL,       0x4015, FLAG,        OBJECT) \
    X(OBJ_FROZEN,           0x4016, FLAG,        OBJECT) \
    X(OBJ_DONT_RCVSHADOW,   0x4017, FLAG,        OBJECT) \
    X(HIERARCHY,            0x4F00, U16,         OBJECT) \
    X(PARENT_OBJECT,        0x4F10, U16,         OBJECT) \
    X(N_TRI_OBJECT,         0x4100, CONTAINER,   OBJECT) \
    X(POINT_ARRAY,          0x4110, POINT_ARRAY, MESH) \
    X(POINT_FLAG_ARRAY,     0x4111, POINT_FLAGS, MESH) \
    X(FACE_ARRAY,           0x4120, FACE_ARRAY,  MESH) \
    X(MSH_MAT_GROUP,        0x4130, MAT_GROUP,   FACES) \
    X(TEX_VERTS,            0x4140, TEX_VERTS,   MESH) \
    X(SMOOTH_GROUP,         0x4150, SMOOTH_GROUP, FACES) \
    X(MESH_MATRIX,          0x4160, MATRIX,      MESH) \
    X(MESH_COLOR,           0x4165, U8,          MESH) \
    X(MESH_TEXTURE_INFO,    0x4170, TEXINFO,     MESH) \
    X(PROC_NAME,            0x4181, STRZ,        OBJ_MESH) \
    X(PROC_DATA,            0x4182, OPAQUE,      OBJ_MESH) \
    X(MSH_BOXMAP,           0x4190, BOXMAP,      FACES_MESH) \
    /* lights and cameras */ \
    X(N_DIRECT_LIGHT,       0x4600, LIGHT,       OBJECT) \
    X(DL_SPOTLIGHT,         0x4610, SPOTLIGHT,   LIGHT) \
    X(DL_OFF,               0x4620, FLAG,        LIGHT_SPOT) \
    X(DL_ATTENUATE,         0x4625, FLAG,        LIGHT_SPOT) \
    X(DL_RAYSHADE,          0x4627, FLAG,        LIGHT_SPOT) \
    X(DL_SHADOWED,          0x4630, FLAG,        LIGHT_SPOT) \
    X(DL_LOCAL_SHADOW,      0x4640, OPAQUE,      LIGHT_SPOT) \
    X(DL_LOCAL_SHADOW2,     0x4641, LOCAL_SHADOW, LIGHT_SPOT) \
    X(DL_SEE_CONE,          0x4650, FLAG,        LIGHT_SPOT) \
    X(DL_SPOT_RECTANGULAR,  0x4651, FLAG,        LIGHT_SPOT) \
    X(DL_SPOT_OVERSHOOT,    0x4652, FLAG,        LIGHT_SPOT) \
    X(DL_SPOT_PROJECTOR,    0x4653, STRZ,        LIGHT_SPOT) \
    X(DL_EXCLUDE,           0x4654, STRZ,        LIGHT_SPOT) \
    X(DL_RANGE,             0x4655, OPAQUE,      LIGHT_SPOT) \
    X(DL_SPOT_ROLL,         0x4656, FLOAT,       LIGHT_SPOT) \
    X(DL_SPOT_ASPECT,       0x4657, FLOAT,       LIGHT_SPOT) \
    X(DL_RAY_BIAS,          0x4658, FLOAT,       LIGHT_SPOT) \
    X(DL_INNER_RANGE,       0x4659, FLOAT,       LIGHT_SPOT) \
    X(DL_OUTER_RANGE,       0x465A, FLOAT,       LIGHT_SPOT) \
    X(DL_MULTIPLIER,        0x465B, FLOAT,       LIGHT_SPOT) \
    X(N_AMBIENT_LIGHT,      0x4680, OPAQUE,      OBJECT) \
    X(N_CAMERA,             0x4700, CAMERA,      OBJECT) \
    X(CAM_SEE_CONE,         0x4710, FLAG,        CAMERA) \
    X(CAM_RANGES,           0x4720, RANGE,       CAMERA) \
    /* viewports ("window settings") */ \
    X(VIEWPORT_LAYOUT_OLD,  0x7000, OPAQUE,      VIEWPORT) \
    X(VIEWPORT_LAYOUT,      0x7001, VIEW_LAYOUT, VIEWPORT) \
    X(VIEWPORT_DATA_OLD,    0x7010, OPAQUE,      LAYOUT) \
    X(VIEWPORT_DATA,        0x7011, VIEW_DATA,   LAYOUT) \
    X(VIEWPORT_DATA_3,      0x7012, VIEW_DATA,   LAYOUT) \
    X(VIEWPORT_SIZE,        0x7020, VIEW_SIZE,   LAYOUT) \
    X(NETWORK_VIEW,         0x7030, OPAQUE,      VIEWPORT) \
    /* materials */ \
    X(MAT_ENTRY,            0xAFFF, CONTAINER,   MATLIB) \
    X(MAT_NAME,             0xA000, STRZ,        MAT) \
    X(MAT_AMBIENT,          0xA010, CONTAINER,   MAT) \
    X(MAT_DIFFUSE,          0xA020, CONTAINER,   MAT) \
    X(MAT_SPECULAR,         0xA030, CONTAINER,   MAT) \
    X(MAT_SHININESS,        0xA040, CONTAINER,   MAT) \
    X(MAT_SHIN2PCT,         0xA041, CONTAINER,   MAT) \
    X(MAT_SHIN3PCT,         0xA042, CONTAINER,   MAT) \
    X(MAT_TRANSPARENCY,     0xA050, CONTAINER,   MAT) \
    X(MAT_XPFALL,           0xA052, CONTAINER,   MAT) \
    X(MAT_REFBLUR,          0xA053, CONTAINER,   MAT) \
    X(MAT_SELF_ILLUM,       0xA080, FLAG,        MAT) \
    X(MAT_TWO_SIDE,         0xA081, FLAG,        MAT) \
    X(MAT_DECAL,            0xA082, FLAG,        MAT) \
    X(MAT_ADDITIVE,         0xA083, FLAG,        MAT) \
    X(MAT_SELF_ILPCT,       0xA084, CONTAINER,   MAT) \
    X(MAT_WIRE,             0xA085, FLAG,        MAT) \
    X(MAT_WIRE_SIZE,        0xA087, FLOAT,       MAT) \
    X(MAT_FACEMAP,          0xA088, FLAG,        MAT) \
    X(MAT_XPFALLIN,         0xA08A, FLAG,        MAT) \
    X(MAT_PHONGSOFT,        0xA08C, FLAG,        MAT) \
    X(MAT_WIREABS,          0xA08E, FLAG,        MAT) \
    X(MAT_SHADING,          0xA100, U16,         MAT) \
    X(MAT_USE_XPFALL,       0xA240, FLAG,        MAT) \
    X(MAT_USE_REFBLUR,      0xA250, FLAG,        MAT) \
    X(MAT_BUMP_PERCENT,     0xA252, U16,         MAT_BUMP) \
    X(MAT_TEXMAP,           0xA200, CONTAINER,   MAT) \
    X(MAT_SPECMAP,          0xA204, CONTAINER,   MAT) \
    X(MAT_OPACMAP,          0xA210, CONTAINER,   MAT) \
    X(MAT_REFLMAP,          0xA220, CONTAINER,   MAT) \
    X(MAT_BUMPMAP,          0xA230, CONTAINER,   MAT) \
    X(MAT_TEX2MAP,          0xA33A, CONTAINER,   MAT) \
    X(MAT_SHINMAP,          0xA33C, CONTAINER,   MAT) \
    X(MAT_SELFIMAP,         0xA33D, CONTAINER,   MAT) \
    X(MAT_TEXMASK,          0xA33E, CONTAINER,   MAT) \
    X(MAT_TEX2MASK,         0xA340, CONTAINER,   MAT) \
    X(MAT_OPACMASK,         0xA342, CONTAINER,   MAT) \
    X(MAT_BUMPMASK,         0xA344, CONTAINER,   MAT) \
    X(MAT_SHINMASK,         0xA346, CONTAINER,   MAT) \
    X(MAT_SPECMASK,         0xA348, CONTAINER,   MAT) \
    X(MAT_SELFIMASK,        0xA34A, CONTAINER,   MAT) \
    X(MAT_REFLMASK,         0xA34C, CONTAINER,   MAT) \
    X(MAT_MAPNAME,          0xA300, STRZ,        MAP) \
    X(MAT_ACUBIC,           0xA310, ACUBIC,      MAT_MAP) \
    X(MAT_SXP_TEXT_DATA,    0xA320, OPAQUE,      MAP) \
    X(MAT_SXP_TEXT2_DATA,   0xA321, OPAQUE,      MAP) \
    X(MAT_SXP_OPAC_DATA,    0xA322, OPAQUE,      MAP) \
    X(MAT_SXP_BUMP_DATA,    0xA324, OPAQUE,      MAP) \
    X(MAT_SXP_SPEC_DATA,    0xA325, OPAQUE,      MAP) \
    X(MAT_SXP_SHIN_DATA,    0xA326, OPAQUE,      MAP) \
    X(MAT_SXP_SELFI_DATA,   0xA328, OPAQUE,      MAP) \
    X(MAT_SXP_TEXTMASK_DATA, 0xA32A, OPAQUE,     MAP) \
    X(MAT_SXP_TEXT2MASK_DATA, 0xA32C, OPAQUE,    MAP) \
    X(MAT_SXP_OPACMASK_DATA, 0xA32E, OPAQUE,     MAP) \
    X(MAT_SXP_BUMPMASK_DATA, 0xA330, OPAQUE,     MAP) \
    X(MAT_SXP_SPECMASK_DATA, 0xA332, OPAQUE,     MAP) \
    X(MAT_SXP_SHINMASK_DATA, 0xA334, OPAQUE,     MAP) \
    X(MAT_SXP_SELFIMASK_DATA, 0xA336, OPAQUE,    MAP) \
    X(MAT_SXP_REFLMASK_DATA, 0xA338, OPAQUE,     MAP) \
    X(MAT_MAP_TILING,       0xA351, U16,         MAP) \
    X(MAT_MAP_TEXBLUR,      0xA353, FLOAT,       MAP) \
    X(MAT_MAP_USCALE,       0xA354, FLOAT,       MAP) \
    X(MAT_MAP_VSCALE,       0xA356, FLOAT,       MAP) \
    X(MAT_MAP_UOFFSET,      0xA358, FLOAT,       MAP) \
    X(MAT_MAP_VOFFSET,      0xA35A, FLOAT,       MAP) \
    X(MAT_MAP_ANG,          0xA35C, FLOAT,       MAP) \
    X(MAT_MAP_COL1,         0xA360, COLOR_24,    MAP) \
    X(MAT_MAP_COL2,         0xA362, COLOR_24,    MAP) \
    X(MAT_MAP_RCOL,         0xA364, COLOR_24,    MAP) \
    X(MAT_MAP_GCOL,         0xA366, COLOR_24,    MAP) \
    X(MAT_MAP_BCOL,         0xA368, COLOR_24,    MAP) \
    /* keyframer */ \
    X(KFDATA,               0xB000, CONTAINER,   MAIN_PRJ) \
    X(AMBIENT_NODE_TAG,     0xB001, CONTAINER,   KF) \
    X(OBJECT_NODE_TAG,      0xB002, CONTAINER,   KF) \
    X(CAMERA_NODE_TAG,      0xB003, CONTAINER,   KF) \
    X(TARGET_NODE_TAG,      0xB004, CONTAINER,   KF) \
    X(LIGHT_NODE_TAG,       0xB005, CONTAINER,   KF) \
    X(L_TARGET_NODE_TAG,    0xB006, CONTAINER,   KF) \
    X(SPOTLIGHT_NODE_TAG,   0xB007, CONTAINER,   KF) \
    X(KFSEG,                0xB008, KFSEG,       KF) \
    X(KFCURTIME,            0xB009, U32,         KF) \
    X(KFHDR,                0xB00A, KFHDR,       KF) \
    X(NODE_HDR,             0xB010, NODE_HDR,    NODE) \
    X(INSTANCE_NAME,        0xB011, STRZ,        NODE) \
    X(PRESCALE,             0xB012, OPAQUE,      NODE) \
    X(PIVOT,                0xB013, VECTOR,      NODE) \
    X(BOUNDBOX,             0xB014, BOX,         NODE) \
    X(MORPH_SMOOTH,         0xB015, FLOAT,       NODE) \
    X(POS_TRACK_TAG,        0xB020, TRACK,       NODE) \
    X(ROT_TRACK_TAG,        0xB021, TRACK,       NODE) \
    X(SCL_TRACK_TAG,        0xB022, TRACK,       NODE) \
    X(FOV_TRACK_TAG,        0xB023, TRACK,       NODE) \
    X(ROLL_TRACK_TAG,       0xB024, TRACK,       NODE) \
    X(COL_TRACK_TAG,        0xB025, TRACK,       NODE) \
    X(MORPH_TRACK_TAG,      0xB026, TRACK,       NODE) \
    X(HOT_TRACK_TAG,        0xB027, TRACK,       NODE) \
    X(FALL_TRACK_TAG,       0xB028, TRACK,       NODE) \
    X(HIDE_TRACK_TAG,       0xB029, TRACK,       NODE) \
    X(NODE_ID,              0xB030, U16,         NODE) \
    X(NODE_PARENT_PATH,     0x80F0, STRZ,        NODE)

/* The material's map and mask blocks (each holds a map name, tiling, scales
 * ...).  LIB3DSC_MAP_LIST(X) calls X(NAME, KIND) once per block: NAME as in
 * LIB3DSC_CHUNK_LIST, KIND the short label lib3dsc_map_kind() returns. */
#define LIB3DSC_MAP_LIST(X) \
    X(MAT_TEXMAP,    "texture1") \
    X(MAT_TEX2MAP,   "texture2") \
    X(MAT_OPACMAP,   "opacity") \
    X(MAT_BUMPMAP,   "bump") \
    X(MAT_SPECMAP,   "specular") \
    X(MAT_SHINMAP,   "shininess") \
    X(MAT_SELFIMAP,  "self_illum") \
    X(MAT_REFLMAP,   "reflection") \
    X(MAT_TEXMASK,   "texture1_mask") \
    X(MAT_TEX2MASK,  "texture2_mask") \
    X(MAT_OPACMASK,  "opacity_mask") \
    X(MAT_BUMPMASK,  "bump_mask") \
    X(MAT_SPECMASK,  "specular_mask") \
    X(MAT_SHINMASK,  "shininess_mask") \
    X(MAT_SELFIMASK, "self_illum_mask") \
    X(MAT_REFLMASK,  "reflection_mask")

/* LIB3DSC_CHUNK_POINT_ARRAY = 0x4110, ... */
typedef enum lib3dsc_chunk_id {
#define LIB3DSC_X_ENUM_(name, id, layout, parents) LIB3DSC_CHUNK_##name = id,
    LIB3DSC_CHUNK_LIST(LIB3DSC_X_ENUM_)
#undef LIB3DSC_X_ENUM_
    LIB3DSC_CHUNK_NONE_ = 0xFFFF
} lib3dsc_chunk_id;

#endif /* LIB3DSC_CHUNKS_H */
