// SPDX-License-Identifier: BSD-3-Clause (this file; the built plugin is GPL-3, see README.md)
#include "plugin.hpp"

#include "export.hpp"
#include "import.hpp"

#include <QFile>

#include <cstdio>

namespace {

const char layer_parameter[] = "MeshLab::IO::3DS::OneLayerPerObject";
const char stored_parameter[] = "MeshLab::IO::3DS::VerticesAsStored";
const char dos_names_parameter[] = "DosTextureNames";

bool is_3ds(const QString &format)
{
    return format.compare("3ds", Qt::CaseInsensitive) == 0;
}

bool is_readable(const QString &format)
{
    return is_3ds(format) || format.compare("prj", Qt::CaseInsensitive) == 0;
}

QString lines(const std::vector<std::string> &list)
{
    QString text;
    for (const std::string &s : list)
        text += QString::fromStdString(s) + "\n";
    return text;
}

// meshlabserver's -i drops a plugin's error string (its importMesh prints
// only "Failed loading"), so what the user must see also goes to stderr.
void tell(const QString &fileName, const QString &text)
{
    std::fprintf(stderr, "%s: %s", qUtf8Printable(fileName), qUtf8Printable(text));
}

std::string joined(const std::vector<std::string> &names)
{
    std::string all;
    for (const std::string &n : names)
        all += (all.empty() ? "" : ", ") + n;
    return all;
}

}  // namespace

QString Lib3dscIOPlugin::pluginName() const
{
    return "IO3DS_lib3dsc";
}

QList<MeshIOInterface::Format> Lib3dscIOPlugin::importFormats() const
{
    return {Format("3D Studio (lib3dsc)", "3DS"), Format("3D Studio project (lib3dsc)", "PRJ")};
}

QList<MeshIOInterface::Format> Lib3dscIOPlugin::exportFormats() const
{
    return {Format("3D Studio (lib3dsc)", "3DS")};
}

void Lib3dscIOPlugin::GetExportMaskCapability(QString &format, int &capability, int &defaultBits) const
{
    capability = defaultBits = is_3ds(format) ? lib3dsc::meshlab::export_capability() : 0;
}

void Lib3dscIOPlugin::initGlobalParameterSet(QAction *, RichParameterList &globals)
{
    if (!globals.hasParameter(layer_parameter))
        globals.addParam(RichBool(layer_parameter, false, "3DS: one layer per object",
                                  "Open each object of a .3ds or .prj file as a layer of its own "
                                  "(default: all objects in one mesh)"));
    if (!globals.hasParameter(stored_parameter))
        globals.addParam(RichBool(stored_parameter, false, "3DS: vertices as stored",
                                  "Open the vertices of a .3ds or .prj file as the file stores them "
                                  "(default: where 3D Studio's keyframer draws them at the segment "
                                  "start, instances included)"));
}

void Lib3dscIOPlugin::initSaveParameter(const QString &format, MeshModel &, RichParameterList &par)
{
    if (is_3ds(format) && !par.hasParameter(dos_names_parameter))
        par.addParam(RichBool(dos_names_parameter, false, "8.3 texture names",
                              "Write texture file names in their DOS 8.3 form (IMAGE1.JPG), the only "
                              "kind 3D Studio for DOS opens (default: as the mesh holds them)"));
}

bool Lib3dscIOPlugin::open(const QString &format, const QString &fileName, MeshModel &m, int &mask,
                           const RichParameterList &par, vcg::CallBackPos *cb, QWidget *)
{
    mask = 0;
    errorMessage.clear();  // what is left in it after a successful open are warnings
    if (!is_readable(format)) {
        errorMessage = "lib3dsc plugin: cannot read format " + format;
        return false;
    }
    const bool per_object = par.hasParameter(layer_parameter) && par.getBool(layer_parameter);
    const bool as_stored = par.hasParameter(stored_parameter) && par.getBool(stored_parameter);
    const std::string path = QFile::encodeName(fileName).toStdString();
    const lib3dsc::meshlab::ImportResult r = lib3dsc::meshlab::import_3ds(path, m, per_object, as_stored, cb);
    QString warnings;
    if (r.warning_count > 0) {
        warnings = QString("%1 warning(s):\n").arg(r.warning_count) + lines(r.warnings);
        if (r.warning_count > r.warnings.size())
            warnings += QString("(%1 more not listed)\n").arg(r.warning_count - r.warnings.size());
    }
    if (!r.ok) {
        errorMessage = "lib3dsc: " + QString::fromStdString(r.error) + "\n" + warnings;
        tell(fileName, errorMessage);
        return false;
    }
    mask = r.mask;
    if (r.placed)
        Log("lib3dsc: %zu objects drawn %zu times by the keyframer: %zu vertices, %zu faces", r.meshes, r.drawn,
            r.vertices, r.faces);
    else
        Log("lib3dsc: %zu objects, %zu vertices, %zu faces (vertices as stored)", r.meshes, r.vertices, r.faces);
    if (!r.material_names.empty())
        Log("lib3dsc: materials: %s", joined(r.material_names).c_str());
    for (const std::string &t : r.texture_names)
        Log("lib3dsc: texture %s", t.c_str());
    if (!warnings.isEmpty()) {
        // A damaged file opened as far as lenient mode recovers it.
        errorMessage = "lib3dsc: " + warnings;
        Log(GLLogStream::WARNING, qUtf8Printable(warnings));
        tell(fileName, errorMessage);
    }
    return true;
}

bool Lib3dscIOPlugin::save(const QString &format, const QString &fileName, MeshModel &m, const int mask,
                           const RichParameterList &par, vcg::CallBackPos *, QWidget *)
{
    errorMessage.clear();
    if (!is_3ds(format)) {
        errorMessage = "lib3dsc plugin: cannot write format " + format;
        return false;
    }
    const bool dos_names = par.hasParameter(dos_names_parameter) && par.getBool(dos_names_parameter);
    const lib3dsc::meshlab::ExportResult r =
        lib3dsc::meshlab::export_3ds(QFile::encodeName(fileName).toStdString(), m.cm, mask, dos_names);
    if (!r.ok) {
        errorMessage = "lib3dsc: " + QString::fromStdString(r.error) + "\n";
        tell(fileName, errorMessage);
        return false;
    }
    for (const std::string &note : r.notes)
        Log("lib3dsc: %s", note.c_str());
    return true;
}
