/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | efaDemFoam: CFD-DEM of the Erosion Function
   \\    /   O peration     | Apparatus, built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of efaDemFoam, distributed under the terms of the GNU
    General Public License version 3 or later (see LICENSE), as OpenFOAM.

\*---------------------------------------------------------------------------*/

#include "grainField.H"
#include "grainStorage.H"
#include "UIndirectList.H"
#include "OStringStream.H"
#include "OSspecific.H"
#include <cmath>

// * * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace Foam
{
namespace grainFieldDetail
{

// The fault of one value ("" if none), by type
inline string valueFault
(
    const scalar v,
    const unsigned options,
    const string& what,
    const label,
    const string&
)
{
    if
    (
        (options & grainFieldBase::positive)
     && (!std::isfinite(v) || !(v > 0))
    )
    {
        return what + " " + Foam::name(v) + " (not > 0)";
    }
    if (!std::isfinite(v))
    {
        return "a value that is not a finite number: " + Foam::name(v);
    }
    return string();
}

inline string valueFault
(
    const vector& v,
    const unsigned,
    const string&,
    const label,
    const string&
)
{
    if (!std::isfinite(v.x()) || !std::isfinite(v.y()) || !std::isfinite(v.z()))
    {
        OStringStream os;
        os  << "a value that is not a finite number: " << v;
        return os.str();
    }
    return string();
}

inline string valueFault
(
    const label v,
    const unsigned options,
    const string& what,
    const label nIndex,
    const string& indexSource
)
{
    if ((options & grainFieldBase::index) && (v < 0 || v >= nIndex))
    {
        return
            what + " " + Foam::name(v) + " (" + indexSource + " has "
          + Foam::name(nIndex) + ")";
    }
    return string();
}

inline string valueFault
(
    const bool,
    const unsigned,
    const string&,
    const label,
    const string&
)
{
    return string();
}


// A value of the file in the storage type; false if it is not one
template<class Type>
inline bool fromFile(const Type& in, Type& out)
{
    out = in;
    return true;
}

inline bool fromFile(const label& in, bool& out)
{
    out = (in != 0);
    return in == 0 || in == 1;
}

} // End namespace grainFieldDetail
} // End namespace Foam


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Type>
Foam::grainField<Type>::grainField
(
    grainStorage& storage,
    const word& name,
    const unsigned options,
    const string& what
)
:
    grainFieldBase(storage, name, options, what),
    DynamicList<Type>()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Foam::List<typename Foam::grainField<Type>::fileType>
Foam::grainField<Type>::fileValues(const labelUList& sel) const
{
    List<fileType> values(sel.size());
    forAll(sel, k)
    {
        values[k] = fileType((*this)[sel[k]]);
    }
    return values;
}


template<class Type>
void Foam::grainField<Type>::appendZero()
{
    this->append(Type(Zero));
}


template<class Type>
void Foam::grainField<Type>::compact(const labelUList& kept)
{
    forAll(kept, k)
    {
        if (kept[k] != k)
        {
            (*this)[k] = (*this)[kept[k]];
        }
    }
    this->setSize(kept.size());
}


template<class Type>
void Foam::grainField<Type>::reorder(const labelUList& order)
{
    List<Type> sorted(UIndirectList<Type>(*this, order));
    this->transfer(sorted);
}


template<class Type>
void Foam::grainField<Type>::appendFrom(const grainFieldBase& other)
{
    const grainField<Type>& from = static_cast<const grainField<Type>&>(other);
    forAll(from, i)
    {
        this->append(from[i]);
    }
}


template<class Type>
void Foam::grainField<Type>::transferFrom(grainFieldBase& other)
{
    this->transfer(static_cast<grainField<Type>&>(other));
}


template<class Type>
void Foam::grainField<Type>::readFile
(
    const Time& runTime,
    const fileName& dir,
    const label n
)
{
    const fileName file(dir/name_);
    if (n >= 0 && !isFile(file))
    {
        FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file)
            << "Missing grain file " << file << ": the cloud in " << dir
            << " has " << storage_.fieldNames()[0] << " (" << n
            << " grains) but not " << name_ << "; a cloud needs every one of"
            << storage_.restartNames().c_str()
            << exit(FatalIOError);
    }
    List<fileType> values;
    grainStorage::readListFile(runTime, file, values);
    if (n >= 0 && values.size() != n)
    {
        FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file)
            << "The grain file " << file << " has " << values.size()
            << " entries but " << (dir/storage_.fieldNames()[0]) << " has "
            << n << ": every per-grain list of the cloud needs one entry per"
            << " grain (a truncated or mixed-up file)"
            << exit(FatalIOError);
    }
    this->setSize(values.size());
    forAll(values, i)
    {
        if (!grainFieldDetail::fromFile(values[i], (*this)[i]))
        {
            FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file)
                << "The grain file " << file << ": "
                << storage_.grainName(i).c_str() << " has " << what_.c_str()
                << " " << values[i] << " (not 0 or 1)"
                << exit(FatalIOError);
        }
    }
}


template<class Type>
void Foam::grainField<Type>::writeFile
(
    const Time& runTime,
    const word& instance,
    const fileName& local,
    const labelUList& sel
) const
{
    grainStorage::writeList(runTime, instance, local, name_, fileValues(sel));
}


template<class Type>
void Foam::grainField<Type>::gatherAll()
{
    List<fileType> values(fileValues(identity(this->size())));
    grainStorage::gatherAll(values);
    this->setSize(values.size());
    forAll(values, i)
    {
        grainFieldDetail::fromFile(values[i], (*this)[i]);
    }
}


template<class Type>
void Foam::grainField<Type>::packValues
(
    Ostream& os,
    const labelUList& sel
) const
{
    // label, bool, scalar, vector: contiguous, sent as raw bytes
    List<Type> values(sel.size());
    forAll(sel, k)
    {
        values[k] = (*this)[sel[k]];
    }
    if (values.size())
    {
        os.write
        (
            reinterpret_cast<const char*>(values.cdata()),
            std::streamsize(values.size()*sizeof(Type))
        );
    }
}


template<class Type>
void Foam::grainField<Type>::unpackValues(Istream& is, const label n)
{
    if (n <= 0)
    {
        return;
    }
    List<Type> values(n);
    is.read
    (
        reinterpret_cast<char*>(values.data()),
        std::streamsize(n*sizeof(Type))
    );
    for (const Type& v : values)
    {
        this->append(v);
    }
}


template<class Type>
Foam::string Foam::grainField<Type>::fault
(
    const label i,
    const label nIndex,
    const string& indexSource
) const
{
    return grainFieldDetail::valueFault
    (
        (*this)[i], options_, what_, nIndex, indexSource
    );
}


// ************************************************************************* //
