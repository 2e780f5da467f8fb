// hfnpr glue for POV-Ray's density_file pattern: the extended DF3 of
// shared/formats/df3-extended.md (Float/Int/Char, Binary/Text, endianness, [Cyclic]).
//
// Compiled inside POV-Ray's source/backend/pattern/pattern.cpp, which includes this file
// (patch 0002-extended-df3.patch); it is the only place where npr's volume code meets
// POV-Ray's DENSITY_FILE types. Stock DF3 files never reach it: they keep stock's reader and
// stock's lookup, bit for bit.
//
// An extended file's samples live in an npr::Volume owned by DENSITY_FILE_DATA::Npr_Volume
// (Type stays 0, so no stock array is allocated); it is looked up voxel-centred in every
// interpolation mode, and [Cyclic] Off clamps at the faces instead of wrapping.

#include <string>
#include <vector>

#include "npr/df3.h"
#include "npr/density_lookup.h"

namespace pov
{

// Density files with more samples than this are refused with a parse error before anything
// is allocated (2^28 samples: 1 GiB as floats). Documented in README.md.
static const std::uint64_t kNprMaxDensityFileSamples = std::uint64_t(1) << 28;

bool Npr_Read_Density_File(IStream *file, DENSITY_FILE *df, std::string& error)
{
	error.clear();
	if(file == NULL || df == NULL || df->Data == NULL || df->Data->Name == NULL)
		return false;

	const std::string name(df->Data->Name);
	char head[6] = { 0, 0, 0, 0, 0, 0 };
	file->seekg(0);
	size_t got = 0;
	for(; got < sizeof(head); got++)
	{
		int c = file->Read_Byte();
		if(c == EOF)
			break;
		head[got] = (char)c;
	}
	file->clearstate();
	file->seekg(0);
	if(!npr::looksLikeExtendedDf3(head, got))
		return false;   // a stock DF3: stock's reader handles it

	file->seekg(0, IOBase::seek_end);
	const POV_LONG length = file->tellg();
	file->seekg(0);
	if(length < 0)
	{
		error = name + ": cannot determine the file's length";
		delete file;
		return true;
	}

	npr::Df3ReadOptions options;
	options.maxSamples = kNprMaxDensityFileSamples;

	// Check the header (sizes, limits, data length) on its first 4 KiB before reading it all.
	std::vector<unsigned char> bytes(std::min<POV_LONG>(length, 4096 + 6));
	file->read(&bytes[0], bytes.size());
	try
	{
		npr::readDf3Header(&bytes[0], bytes.size(), std::uint64_t(length), name, options);
	}
	catch(const npr::Df3Error& e)
	{
		error = e.what();
		delete file;
		return true;
	}
	file->seekg(0);
	bytes.resize(size_t(length));
	file->read(&bytes[0], bytes.size());

	npr::Volume* volume = new npr::Volume();
	error = npr::tryReadDf3(&bytes[0], bytes.size(), name, *volume, options);
	delete file;
	if(!error.empty())
	{
		delete volume;
		return true;
	}
	df->Data->Npr_Volume = volume;
	df->Data->Sx = volume->nx();
	df->Data->Sy = volume->ny();
	df->Data->Sz = volume->nz();
	df->Data->Type = 0;
	return true;
}

// The extended volume of a density_file pattern, or NULL for stock files and other patterns.
static inline const npr::Volume* Npr_Extended_Volume(const TPATTERN *TPat)
{
	const DENSITY_FILE *df = TPat->Vals.Density_File;
	if(df == NULL || df->Data == NULL || df->Data->Type != 0)
		return NULL;
	return df->Data->Npr_Volume;
}

static inline DBL Npr_Extended_Density(const npr::Volume& volume, int interpolation, const VECTOR EPoint)
{
	const npr::Vec3 p = { EPoint[X], EPoint[Y], EPoint[Z] };
	return npr::lookupExtendedDensity(volume, npr::interpolationFromPovray(interpolation), p);
}

}
