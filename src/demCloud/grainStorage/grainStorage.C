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

#include "grainStorage.H"
#include "Time.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::grainFieldBase::grainFieldBase
(
    grainStorage& storage,
    const word& name,
    const unsigned options,
    const string& what
)
:
    storage_(storage),
    name_(name),
    options_(options),
    what_(what)
{
    storage.registerField(this);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::grainStorage::registerField(grainFieldBase* field)
{
    fields_.append(field);
}


Foam::wordList Foam::grainStorage::fieldNames() const
{
    wordList names(fields_.size());
    forAll(fields_, fieldi)
    {
        names[fieldi] = fields_[fieldi]->name();
    }
    return names;
}


Foam::string Foam::grainStorage::restartNames() const
{
    string names;
    for (const grainFieldBase* f : fields_)
    {
        if (f->isRestart())
        {
            names += " " + f->name();
        }
    }
    return names;
}


Foam::string Foam::grainStorage::grainName(const label i) const
{
    return "grain " + Foam::name(i);
}


Foam::label Foam::grainStorage::appendZeroGrain()
{
    for (grainFieldBase* f : fields_)
    {
        f->appendZero();
    }
    return nGrains() - 1;
}


Foam::labelList Foam::grainStorage::compactGrains(const UList<bool>& keep)
{
    const label n = nGrains();
    labelList oldToNew(n, -1);
    DynamicList<label> kept(n);
    for (label i = 0; i < n; ++i)
    {
        if (keep[i])
        {
            oldToNew[i] = kept.size();
            kept.append(i);
        }
    }
    if (kept.size() < n)
    {
        for (grainFieldBase* f : fields_)
        {
            f->compact(kept);
        }
    }
    return oldToNew;
}


void Foam::grainStorage::reorderGrains(const labelUList& order)
{
    for (grainFieldBase* f : fields_)
    {
        f->reorder(order);
    }
}


void Foam::grainStorage::appendGrains(const grainStorage& other)
{
    forAll(fields_, fieldi)
    {
        fields_[fieldi]->appendFrom(*other.fields_[fieldi]);
    }
}


void Foam::grainStorage::transferGrains(grainStorage& other)
{
    forAll(fields_, fieldi)
    {
        fields_[fieldi]->transferFrom(*other.fields_[fieldi]);
    }
}


void Foam::grainStorage::clearGrains()
{
    for (grainFieldBase* f : fields_)
    {
        f->clearGrains();
    }
}


void Foam::grainStorage::readGrains(const Time& runTime, const fileName& dir)
{
    clearGrains();
    label n = -1;
    for (grainFieldBase* f : fields_)
    {
        if (f->isRestart())
        {
            f->readFile(runTime, dir, n);
            n = f->nGrains();
        }
    }
    // The derived fields: zero, set by the derived class
    for (grainFieldBase* f : fields_)
    {
        if (!f->isRestart())
        {
            for (label i = 0; i < n; ++i)
            {
                f->appendZero();
            }
        }
    }
}


void Foam::grainStorage::writeGrains
(
    const Time& runTime,
    const word& instance,
    const fileName& local,
    const labelUList& sel
) const
{
    for (const grainFieldBase* f : fields_)
    {
        if (f->isRestart())
        {
            f->writeFile(runTime, instance, local, sel);
        }
    }
}


void Foam::grainStorage::gatherGrains()
{
    for (grainFieldBase* f : fields_)
    {
        f->gatherAll();
    }
}


void Foam::grainStorage::packGrains
(
    Ostream& os,
    const labelUList& sel
) const
{
    os << label(sel.size());
    for (const grainFieldBase* f : fields_)
    {
        f->packValues(os, sel);
    }
}


Foam::label Foam::grainStorage::unpackGrains(Istream& is)
{
    label n = 0;
    is >> n;
    for (grainFieldBase* f : fields_)
    {
        f->unpackValues(is, n);
    }
    return n;
}


void Foam::grainStorage::checkGrains
(
    const fileName& dir,
    const label nIndex,
    const string& indexSource
) const
{
    const label n = nGrains();
    for (label i = 0; i < n; ++i)
    {
        for (const grainFieldBase* f : fields_)
        {
            if (!f->isRestart())
            {
                continue;
            }
            const string what(f->fault(i, nIndex, indexSource));
            if (what.size())
            {
                FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, dir/f->name())
                    << "The grain file " << (dir/f->name()) << ": "
                    << grainName(i).c_str() << " has " << what.c_str()
                    << exit(FatalIOError);
            }
        }
    }
}


// ************************************************************************* //
