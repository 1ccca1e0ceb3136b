// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkOpenImageIOReader
 * @brief   reads any image OpenImageIO reads (EXR, HDR, TIFF, PNG, JPEG, ...) as vtkImageData
 *
 * vtkOpenImageIOReader reads one image file through OpenImageIO (OIIO) and
 * outputs a vtkImageData of the file's size (width x height x depth), origin
 * (0, 0, 0), spacing (1, 1, 1), with one point array named "ImageScalars"
 * (the active scalars) holding every channel of the file in the file's order;
 * the components are named after OIIO's channel names ("R", "G", "B", "A",
 * "Y", ...).
 *
 * The scalar type: files whose pixels are 8-bit unsigned integers give
 * unsigned char, the file's values unchanged (no colour-space conversion: an
 * sRGB PNG stays sRGB-encoded). Every other pixel type gives float: float
 * and half as stored (linear radiance for EXR and HDR), unsigned integers of
 * 16 or 32 bits normalized to [0, 1] (v / 65535 for 16 bits), signed
 * integers to [-1, 1], as OIIO converts them. Alpha is read as stored
 * (unassociated alpha is not premultiplied: OIIO's "oiio:UnassociatedAlpha"
 * is requested).
 *
 * Rows follow VTK's convention, as vtkPNGReader: row 0 (y = 0) is the
 * image's bottom row, so the file's first scanline is the last row. For a
 * volume (depth > 1) slice z is the file's slice z, each flipped the same
 * way. The data window's offset (an OpenEXR data window not at 0, 0) and the
 * display window are ignored: the pixels read are the data window's.
 *
 * A file with several subimages (multi-part EXR, multi-page TIFF) or MIP
 * levels: the first subimage at its first (finest) MIP level is read. Deep
 * images are refused.
 *
 * RequestInformation opens the file and reads only its header (size, channel
 * count, pixel type). A missing or unreadable file, or one whose pixels fail
 * to decode, is an error (vtkErrorMacro, naming the file and carrying OIIO's
 * message, from OIIO::geterror() or the ImageInput's geterror()), the error
 * code is set, the request fails, and the output is empty (no points, no
 * arrays), also when an earlier read succeeded.
 *
 * Only FileName is used; vtkImageReader2's FileNames, FilePrefix, DataExtent,
 * DataScalarType and friends are set from the file and not read.
 *
 * @sa vtkImageReader2 vtkPNGReader vtkHDRReader vtkTexture
 */
#ifndef vtkOpenImageIOReader_h
#define vtkOpenImageIOReader_h

#include "LocalIlluminationIOModule.h" // for export macro
#include "vtkImageReader2.h"

#include <string> // for the channel and format names

class LOCALILLUMINATIONIO_EXPORT vtkOpenImageIOReader : public vtkImageReader2
{
public:
  static vtkOpenImageIOReader* New();
  vtkTypeMacro(vtkOpenImageIOReader, vtkImageReader2);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * 3 when OIIO has a reader for the file's format and that reader accepts
   * the file's content (OIIO's ImageInput::valid_file), 0 otherwise, also for
   * a missing file. Does not report an error.
   */
  int CanReadFile(const char* fname) override;

  /**
   * The extensions OIIO here reads, space-separated with their dots
   * (".exr .hdr .tif ..."), from OIIO's "extension_list" attribute.
   */
  const char* GetFileExtensions() override;

  /**
   * "OpenImageIO".
   */
  const char* GetDescriptiveName() override { return "OpenImageIO"; }

  /**
   * The channel names of the last header read ("R G B"), space-separated;
   * empty before a successful RequestInformation.
   */
  const char* GetChannelNames() { return this->ChannelNames.c_str(); }

  /**
   * The file's format as OIIO names it ("openexr", "png", ...), from the last
   * header read; empty before a successful RequestInformation.
   */
  const char* GetFormatName() { return this->FormatName.c_str(); }

protected:
  vtkOpenImageIOReader();
  ~vtkOpenImageIOReader() override;

  void ExecuteInformation() override;
  /** The superclass's, without CAN_PRODUCE_SUB_EXTENT: the whole image is always read. */
  int RequestInformation(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkOpenImageIOReader(const vtkOpenImageIOReader&) = delete;
  void operator=(const vtkOpenImageIOReader&) = delete;

  /** Reports `what` for the file, sets the error code and empties the output. */
  void Fail(const std::string& what, unsigned long errorCode);

  std::string ChannelNames;
  std::string FormatName;
  std::string Extensions;
};

#endif
